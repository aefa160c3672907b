# hump random --seed 4242 --count 200 --arm both: scenario 162. The pick transport, handing over into the approach, carries q2 past its lower limit (the target posture is 1 deg above it) and no bounce keeps it inside; planned again with the transport stopping before a rest-to-rest approach, the direct transport clears.
# Random scenario (hump random; docs/random-scenarios.md): seed 2184096286308658142, right arm, 1 objects.
# Pick box_1, place it at place_spot, move home.
units: {length: mm, angle: deg}
robot: {file: "../../../robots/aros.yaml", arm: right}
start_posture: home
objects:
  - {name: table, position: [-666.36, 7.76, 829.81], euler_zyx: [-2.57, 0, 0], shape: {type: box, size: [774.80, 1720.28, 69.84]}, support: true}
  - {name: box_1, position: [-445.83, 778.19, 963.88], euler_zyx: [50.12, 0, 0], shape: {type: box, size: [83.02, 68.44, 194.30]}}
targets:
  - {name: place_spot, position: [-585.05, 359.84, 963.88], euler_zyx: [29.08, -90, 0]}
grasps:
  box_1: {position: [0, 0, 0], euler_zyx: [-90.00, -90, 0], width: 83.02}
task:
  - {name: pick, type: pick, object: box_1, approach: {direction: [0, 0, 1], distance: 112.74}, retreat: {direction: [1, 0, 0], distance: 101.72}}
  - {name: place, type: place, target: place_spot, approach: {direction: [-1, 0, 0], distance: 79.38}, retreat: {direction: [0, 0, -1], distance: 53.10}}
  - {name: move_home, type: move, posture: home}
