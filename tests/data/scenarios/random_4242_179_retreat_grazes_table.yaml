# hump random --seed 4242 --count 200 --arm both: scenario 179. The place retreat, straight in joint space, bends the palm 0.7-0.9 mm into its table clearance from every transport target posture; a bounce posture on the retreat clears it.
# Random scenario (hump random; docs/random-scenarios.md): seed 1977385294647707937, left arm, 1 objects.
# Pick cylinder_1, place it at place_spot, move home.
units: {length: mm, angle: deg}
robot: {file: "../../../robots/aros.yaml", arm: left}
start_posture: home
objects:
  - {name: table, position: [-808.19, -96.44, 854.45], euler_zyx: [6.33, 0, 0], shape: {type: box, size: [928.56, 1874.35, 71.81]}, support: true}
  - {name: cylinder_1, position: [-394.59, -64.49, 968.63], euler_zyx: [0.00, 0, 0], shape: {type: cylinder, diameter: 68.14, height: 152.55}}
targets:
  - {name: place_spot, position: [-607.49, -260.78, 968.63], euler_zyx: [-10.47, 90, 180]}
grasps:
  cylinder_1: {position: [0, 0, 0], euler_zyx: [-65.89, 90, 180], width: 68.14}
task:
  - {name: pick, type: pick, object: cylinder_1, approach: {direction: [0, 0, 1], distance: 65.91}, retreat: {direction: [-1, 0, 0], distance: 60.86}}
  - {name: place, type: place, target: place_spot, approach: {direction: [1, 0, 0], distance: 64.90}, retreat: {direction: [0, 0, -1], distance: 91.10}}
  - {name: move_home, type: move, posture: home}
