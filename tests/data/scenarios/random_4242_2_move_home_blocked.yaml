# hump random --seed 4242 --count 40 --arm both: scenario 2. The move home arrives at home through the placed box: no bounce clears it, and the retries pose the same bounce NLP again.
# Random scenario (hump random; docs/random-scenarios.md): seed 8257948411728831754, right arm, 1 objects.
# Pick box_1, place it at place_spot, move home.
units: {length: mm, angle: deg}
robot: {file: "../../../robots/aros.yaml", arm: right}
start_posture: home
objects:
  - {name: table, position: [-603.57, 120.67, 865.06], euler_zyx: [0.14, 0, 0], shape: {type: box, size: [820.27, 1809.86, 41.32]}, support: true}
  - {name: box_1, position: [-446.21, 491.89, 1015.91], euler_zyx: [0.73, 0, 0], shape: {type: box, size: [66.15, 58.38, 256.37]}}
targets:
  - {name: place_spot, position: [-356.30, 372.08, 1015.91], euler_zyx: [2.69, -90, 0]}
grasps:
  box_1: {position: [0, 0, 0], euler_zyx: [0.00, -90, 0], width: 58.38}
task:
  - {name: pick, type: pick, object: box_1, approach: {direction: [0, 0, 1], distance: 64.75}, retreat: {direction: [1, 0, 0], distance: 82.40}}
  - {name: place, type: place, target: place_spot, approach: {direction: [-1, 0, 0], distance: 58.35}, retreat: {direction: [0, 0, -1], distance: 74.36}}
  - {name: move_home, type: move, posture: home}
