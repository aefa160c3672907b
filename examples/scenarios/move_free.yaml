# The paper's obstacle-free move (Figure 6): ARoS's right hand from home to a pose in front, same orientation.
# Format: docs/scenario-file.md. World frame of ARoS: +z up, +y to the robot's right, the table
# side at negative x.
units: {length: mm, angle: deg}
robot: {file: ../../robots/aros.yaml, arm: right}
start_posture: home

# No objects: nothing to avoid but the robot's own torso.
targets:
  # The palm frame of the home posture (forward kinematics of robots/aros.yaml at home:
  # palm (-221.9, 395.1, 1016.2), x_H ~ +z, z_H ~ (-0.786, -0.618, 0)) moved 228 mm forward,
  # 145 mm to the left and 84 mm up. tests/io/test_scenario_file.cpp checks that the
  # orientation is home's and solves the inverse kinematics to show the pose is reachable.
  - name: front
    position: [-450, 250, 1100]
    quaternion: [0.6671571, 0.2331394, -0.6694121, 0.2289867]

task:
  - name: reach
    type: move
    target: front
