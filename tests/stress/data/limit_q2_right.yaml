# Reproducer (docs/random-scenarios.md, "What verify finds"): pick transport overshoots q2's -95 deg limit between the planner's samples (verify).
# Dumped by HUMP_STRESS_DUMP from an earlier generator (the left hand then had x_G up too).
# Random scenario (hump random; docs/random-scenarios.md): seed 13655843271000615540, right arm, 3 objects.
# Pick box_1, place it at place_spot, move home.
units: {length: mm, angle: deg}
robot: {file: ../../../robots/aros.yaml, arm: right}
start_posture: home
objects:
  - {name: table, position: [-863.62, 7.87, 801.07], euler_zyx: [2.79, 0, 0], shape: {type: box, size: [967.52, 1925.72, 93.52]}, support: true}
  - {name: box_1, position: [-612.91, 767.03, 966.53], euler_zyx: [50.47, 0, 0], shape: {type: box, size: [98.67, 65.94, 233.39]}}
  - {name: box_2, position: [-541.80, 216.97, 936.10], euler_zyx: [76.18, 0, 0], shape: {type: box, size: [150.38, 38.77, 172.54]}}
  - {name: box_3, position: [-591.90, 409.87, 880.12], euler_zyx: [44.39, 0, 0], shape: {type: box, size: [53.37, 127.70, 60.58]}}
targets:
  - {name: place_spot, position: [-477.55, 565.98, 966.53], euler_zyx: [-30.08, -90, 0]}
grasps:
  box_1: {position: [0, 0, 0], euler_zyx: [-90.00, -90, 0], width: 98.67}
task:
  - {name: pick, type: pick, object: box_1, approach: {direction: [0, 0, 1], distance: 77.01}, retreat: {direction: [1, 0, 0], distance: 75.67}}
  - {name: place, type: place, target: place_spot, approach: {direction: [-1, 0, 0], distance: 104.45}, retreat: {direction: [0, 0, -1], distance: 79.61}}
  - {name: move_home, type: move, posture: home}
