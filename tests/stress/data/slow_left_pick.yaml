# Reproducer (docs/random-scenarios.md, "What verify finds"): left-arm pick whose bounce solve hits the 10 s wall-clock limit (21 s plan; was 75 s).
# Dumped by HUMP_STRESS_DUMP from an earlier generator (the left hand then had x_G up too).
# Random scenario (hump random; docs/random-scenarios.md): seed 6558703651643057561, left arm, 2 objects.
# Pick cylinder_1, place it at place_spot, move home.
units: {length: mm, angle: deg}
robot: {file: ../../../robots/aros.yaml, arm: left}
start_posture: home
objects:
  - {name: table, position: [-635.85, 63.74, 748.39], euler_zyx: [2.77, 0, 0], shape: {type: box, size: [846.92, 1749.03, 84.37]}, support: true}
  - {name: cylinder_1, position: [-397.19, -279.71, 895.03], euler_zyx: [0.00, 0, 0], shape: {type: cylinder, diameter: 83.67, height: 204.92}}
  - {name: box_2, position: [-596.49, -275.83, 942.23], euler_zyx: [2.16, 0, 0], shape: {type: box, size: [31.77, 139.01, 299.30]}}
targets:
  - {name: place_spot, position: [-589.31, 0.86, 895.03], euler_zyx: [-47.75, -90, 0]}
grasps:
  cylinder_1: {position: [0, 0, 0], euler_zyx: [-42.78, -90, 0], width: 83.67}
task:
  - {name: pick, type: pick, object: cylinder_1, approach: {direction: [0, 0, 1], distance: 112.12}, retreat: {direction: [1, 0, 0], distance: 79.25}}
  - {name: place, type: place, target: place_spot, approach: {direction: [-1, 0, 0], distance: 73.90}, retreat: {direction: [0, 0, -1], distance: 102.94}}
  - {name: move_home, type: move, posture: home}
