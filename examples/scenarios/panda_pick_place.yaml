# A Franka Emika Panda (its MotionBenchMaker URDF, SRDF and spherized URDF; fingers fixed
# 130 mm apart) picks a can from a table, carries it over a box to the other side and goes
# back to its `ready` posture. The robot files are not in this repository: hump finds them in
# the MotionBenchMaker data (HUMP_MBM_DIR, or VAMP's repository, resources/panda/).
# Format: docs/scenario-file.md; URDF robots: docs/robot-urdf.md.
units: {length: mm, angle: deg}
robot: {mbm: panda}
start_posture: ready
settings: {obstacle_clearance: 10, target_clearance: 5, self_clearance: 0}

objects:
  - name: table             # its top at z = 0, where the robot stands
    position: [500, 0, -20]
    shape: {type: box, size: [700, 1200, 40]}
    support: true
  - name: can
    position: [500, 250, 60]
    shape: {type: cylinder, diameter: 66, height: 120}
  - name: box               # between the can and where it goes
    position: [500, 0, 100]
    shape: {type: box, size: [150, 120, 200]}

targets:
  - name: spot              # where the can's grasp frame goes: 40 mm above its centre
    position: [500, -250, 100]
    euler_zyx: [0, 180, 0]

grasps:
  # From above, 40 mm above its centre: z_G (the approach axis) points down, the fingers
  # close along y_G.
  can: {position: [0, 0, 40], euler_zyx: [0, 180, 0]}

task:
  - name: pick_can
    type: pick
    object: can
    approach: {direction: [0, 0, 1], distance: 80}     # the last 80 mm straight down
    retreat: {direction: [0, 0, -1], distance: 80}     # lift it 80 mm
    keep_upright: {axis: [0, 0, 1], max_tilt: 10}
  - name: place_can
    type: place
    target: spot
    approach: {direction: [0, 0, 1], distance: 80}     # lower it the last 80 mm
    retreat: {direction: [0, 0, -1], distance: 80}     # and back up
    keep_upright: {axis: [0, 0, 1], max_tilt: 10}
  - name: home
    type: move
    posture: ready
