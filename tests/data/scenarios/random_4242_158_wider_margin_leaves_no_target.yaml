# hump random --seed 4242 --count 200 --arm both: scenario 158. No bounce clears the pick transport; the retry with the target posture kept 39.7 mm off its clearances finds no target posture at all, and that failure hid the bounce failure from the via-postures, which plan at the paper margin.
# Random scenario (hump random; docs/random-scenarios.md): seed 7949015995065991778, right arm, 1 objects.
# Pick cylinder_1, place it at place_spot, move home.
units: {length: mm, angle: deg}
robot: {file: "../../../robots/aros.yaml", arm: right}
start_posture: home
objects:
  - {name: table, position: [-654.79, -120.68, 852.93], euler_zyx: [-2.09, 0, 0], shape: {type: box, size: [606.30, 1469.27, 82.71]}, support: true}
  - {name: cylinder_1, position: [-650.41, -99.47, 979.25], euler_zyx: [0.00, 0, 0], shape: {type: cylinder, diameter: 50.60, height: 165.94}}
targets:
  - {name: place_spot, position: [-377.78, 164.14, 979.25], euler_zyx: [54.02, -90, 0]}
grasps:
  cylinder_1: {position: [0, 0, 0], euler_zyx: [27.90, -90, 0], width: 50.60}
task:
  - {name: pick, type: pick, object: cylinder_1, approach: {direction: [0, 0, 1], distance: 95.18}, retreat: {direction: [1, 0, 0], distance: 60.76}}
  - {name: place, type: place, target: place_spot, approach: {direction: [-1, 0, 0], distance: 102.04}, retreat: {direction: [0, 0, -1], distance: 67.07}}
  - {name: move_home, type: move, posture: home}
