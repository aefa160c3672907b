# move_free (examples/scenarios/move_free.yaml) with a 80 mm ball where the straight joint-space
# move to "front" passes: at F1's fingertip of the midway posture between home and the
# baselines' IK goal (the placement tests/baselines/baselines_test.cpp computes, rounded). For
# the baselines' timings in docs/baselines.md; a planner has to go round the ball.
units: {length: mm, angle: deg}
robot: {file: ../../../robots/aros.yaml, arm: right}
start_posture: home

objects:
  - name: ball
    position: [-427.926, 278.034, 1004.195]
    shape: {type: sphere, radius: 40}

targets:
  - name: front
    position: [-450, 250, 1100]
    quaternion: [0.6671571, 0.2331394, -0.6694121, 0.2289867]

task:
  - name: reach
    type: move
    target: front
