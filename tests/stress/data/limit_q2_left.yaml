# Reproducer (docs/random-scenarios.md, "What verify finds"): pick transport overshoots q2's -95 deg limit between the planner's samples (verify).
# Dumped by HUMP_STRESS_DUMP from an earlier generator (the left hand then had x_G up too).
# Random scenario (hump random; docs/random-scenarios.md): seed 14817196703094701840, left arm, 3 objects.
# Pick box_1, place it at place_spot, move home.
units: {length: mm, angle: deg}
robot: {file: ../../../robots/aros.yaml, arm: left}
start_posture: home
objects:
  - {name: table, position: [-685.71, 21.71, 767.47], euler_zyx: [-5.23, 0, 0], shape: {type: box, size: [705.44, 1969.62, 68.76]}, support: true}
  - {name: box_1, position: [-502.72, -556.39, 897.30], euler_zyx: [6.65, 0, 0], shape: {type: box, size: [84.32, 79.62, 186.90]}}
  - {name: box_2, position: [-668.99, -648.44, 825.41], euler_zyx: [0.10, 0, 0], shape: {type: box, size: [160.18, 118.43, 43.12]}}
  - {name: cylinder_3, position: [-703.78, 129.43, 832.93], euler_zyx: [0.00, 0, 0], shape: {type: cylinder, diameter: 45.63, height: 58.17}}
targets:
  - {name: place_spot, position: [-458.49, -315.44, 897.30], euler_zyx: [-21.95, -90, 0]}
grasps:
  box_1: {position: [0, 0, 0], euler_zyx: [0.00, -90, 0], width: 79.62}
task:
  - {name: pick, type: pick, object: box_1, approach: {direction: [0, 0, 1], distance: 100.12}, retreat: {direction: [1, 0, 0], distance: 89.88}}
  - {name: place, type: place, target: place_spot, approach: {direction: [-1, 0, 0], distance: 117.07}, retreat: {direction: [0, 0, -1], distance: 92.86}}
  - {name: move_home, type: move, posture: home}
