# Reproducer (docs/random-scenarios.md, "What verify finds"): 60 mm cylinder; F3's distal capsule 6.4 mm inside it at the grasp (verify).
# Dumped by HUMP_STRESS_DUMP from an earlier generator (the left hand then had x_G up too).
# Random scenario (hump random; docs/random-scenarios.md): seed 8170032527140402033, right arm, 1 objects.
# Pick cylinder_1, place it at place_spot, move home.
units: {length: mm, angle: deg}
robot: {file: ../../../robots/aros.yaml, arm: right}
start_posture: home
objects:
  - {name: table, position: [-795.80, -119.40, 885.07], euler_zyx: [5.41, 0, 0], shape: {type: box, size: [783.81, 1495.79, 61.45]}, support: true}
  - {name: cylinder_1, position: [-727.04, 336.37, 1045.64], euler_zyx: [0.00, 0, 0], shape: {type: cylinder, diameter: 60.13, height: 255.70}}
targets:
  - {name: place_spot, position: [-501.62, 343.81, 1045.64], euler_zyx: [31.57, -90, 0]}
grasps:
  cylinder_1: {position: [0, 0, 0], euler_zyx: [13.93, -90, 0], width: 60.13}
task:
  - {name: pick, type: pick, object: cylinder_1, approach: {direction: [0, 0, 1], distance: 97.72}, retreat: {direction: [1, 0, 0], distance: 77.67}}
  - {name: place, type: place, target: place_spot, approach: {direction: [-1, 0, 0], distance: 76.58}, retreat: {direction: [0, 0, -1], distance: 77.46}}
  - {name: move_home, type: move, posture: home}
