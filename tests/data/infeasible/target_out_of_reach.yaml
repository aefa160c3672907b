# Well-formed but infeasible (exit 3, not 2): the bottle is picked, then to be placed on the far
# end of a 3 m table, 2.5 m from the shoulder (the arm reaches 1.044 m). The planner answers with
# "target unreachable" for the place's transport; tests/stress/hostile_input_test.cpp.
units: {length: mm, angle: deg}
robot: {file: ../../../robots/aros.yaml, arm: right}
start_posture: home
objects:
  - name: table
    position: [-1600, 0, 850]
    shape: {type: box, size: [3000, 2000, 100]}
    support: true
  - name: bottle
    position: [-280, 100, 1001]
    shape: {type: cylinder, diameter: 92, height: 198}
targets:
  - name: far_end
    position: [-2500, 100, 1001]
    euler_zyx: [75, -90, 0]
grasps:
  bottle: {position: [0, 0, 0], euler_zyx: [75, -90, 0]}
task:
  - name: pick
    type: pick
    object: bottle
    approach: {direction: [0, 0, 1], distance: 100}
    retreat: {direction: [1, 0, 0], distance: 100}
  - name: place
    type: place
    target: far_end
    approach: {direction: [-1, 0, 0], distance: 100}
