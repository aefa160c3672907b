# hump random --seed 4242 --count 200 --arm both: scenario 160. The place retreat is short of the forearm-table clearance by 0.06-0.4 mm from every transport target posture, and the bounce postures of the retreat do not clear it: the movement fails, within its budget of retreat bounce NLPs.
# Random scenario (hump random; docs/random-scenarios.md): seed 7471538273543728773, right arm, 2 objects.
# Pick cylinder_1, place it at place_spot, move home.
units: {length: mm, angle: deg}
robot: {file: "../../../robots/aros.yaml", arm: right}
start_posture: home
objects:
  - {name: table, position: [-607.07, -140.60, 768.95], euler_zyx: [5.80, 0, 0], shape: {type: box, size: [695.24, 1794.40, 58.89]}, support: true}
  - {name: cylinder_1, position: [-548.82, 121.81, 881.16], euler_zyx: [0.00, 0, 0], shape: {type: cylinder, diameter: 99.17, height: 161.52}}
  - {name: box_2, position: [-517.78, -101.43, 816.85], euler_zyx: [75.53, 0, 0], shape: {type: box, size: [141.02, 81.02, 32.90]}}
targets:
  - {name: place_spot, position: [-727.60, 121.87, 881.16], euler_zyx: [11.58, -90, 0]}
grasps:
  cylinder_1: {position: [0, 0, 0], euler_zyx: [55.70, -90, 0], width: 99.17}
task:
  - {name: pick, type: pick, object: cylinder_1, approach: {direction: [0, 0, 1], distance: 96.11}, retreat: {direction: [1, 0, 0], distance: 115.08}}
  - {name: place, type: place, target: place_spot, approach: {direction: [-1, 0, 0], distance: 57.16}, retreat: {direction: [0, 0, -1], distance: 80.53}}
  - {name: move_home, type: move, posture: home}
