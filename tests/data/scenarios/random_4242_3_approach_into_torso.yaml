# hump random --seed 4242 --count 40 --arm both: scenario 3. The paper's pick target posture puts the forearm 3.3 mm into the torso clearance on the approach; another from the seeds plans.
# Random scenario (hump random; docs/random-scenarios.md): seed 9399726534570912408, left arm, 2 objects.
# Pick box_1, place it at place_spot, move home.
units: {length: mm, angle: deg}
robot: {file: "../../../robots/aros.yaml", arm: left}
start_posture: home
objects:
  - {name: table, position: [-730.56, 106.78, 804.55], euler_zyx: [7.57, 0, 0], shape: {type: box, size: [778.13, 1507.05, 54.95]}, support: true}
  - {name: box_1, position: [-434.29, 150.31, 946.59], euler_zyx: [17.70, 0, 0], shape: {type: box, size: [95.11, 59.02, 225.13]}}
  - {name: box_2, position: [-653.93, -469.54, 936.73], euler_zyx: [35.93, 0, 0], shape: {type: box, size: [199.47, 116.31, 205.39]}}
targets:
  - {name: place_spot, position: [-698.79, -183.42, 946.59], euler_zyx: [-17.84, 90, 180]}
grasps:
  box_1: {position: [0, 0, 0], euler_zyx: [-90.00, 90, 180], width: 95.11}
task:
  - {name: pick, type: pick, object: box_1, approach: {direction: [0, 0, 1], distance: 71.41}, retreat: {direction: [-1, 0, 0], distance: 81.52}}
  - {name: place, type: place, target: place_spot, approach: {direction: [1, 0, 0], distance: 73.48}, retreat: {direction: [0, 0, -1], distance: 107.17}}
  - {name: move_home, type: move, posture: home}
