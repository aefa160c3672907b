# Bad scene file, case "not_a_map": the top level is a sequence
# (the minimal valid file tests/io/data/scene_minimal.yaml with this one defect)
- objects
- targets
