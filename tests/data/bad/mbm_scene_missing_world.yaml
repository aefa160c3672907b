# Minimal valid MotionBenchMaker scene (moveit_msgs/PlanningScene); each
# tests/data/bad/mbm_scene_*.yaml is this file with one defect.
name: ""
robot_model_name: panda
allowed_collision_matrix:
  entry_names: [panda_hand, panda_link0, panda_link1]
  entry_values:
    - [false, false, true]
    - [false, false, true]
    - [true, true, false]
