# hump random --seed 4242 --count 200 --arm both: scenario 69. The pick transport arrives at its target posture through the forearm-torso clearance (no bounce helps so late); through a via-posture it clears, stopping before a rest-to-rest approach.
# Random scenario (hump random; docs/random-scenarios.md): seed 12728995777253743255, left arm, 1 objects.
# Pick box_1, place it at place_spot, move home.
units: {length: mm, angle: deg}
robot: {file: "../../../robots/aros.yaml", arm: left}
start_posture: home
objects:
  - {name: table, position: [-657.66, -20.98, 825.44], euler_zyx: [5.71, 0, 0], shape: {type: box, size: [945.16, 1297.68, 45.48]}, support: true}
  - {name: box_1, position: [-560.49, -448.37, 963.22], euler_zyx: [27.12, 0, 0], shape: {type: box, size: [46.92, 73.86, 226.09]}}
targets:
  - {name: place_spot, position: [-558.81, -39.11, 963.22], euler_zyx: [-37.14, 90, 180]}
grasps:
  box_1: {position: [0, 0, 0], euler_zyx: [0.00, 90, 180], width: 73.86}
task:
  - {name: pick, type: pick, object: box_1, approach: {direction: [0, 0, 1], distance: 73.20}, retreat: {direction: [-1, 0, 0], distance: 114.35}}
  - {name: place, type: place, target: place_spot, approach: {direction: [1, 0, 0], distance: 94.45}, retreat: {direction: [0, 0, -1], distance: 74.41}}
  - {name: move_home, type: move, posture: home}
