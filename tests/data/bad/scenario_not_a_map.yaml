# Scenario that is a sequence, not a map.
- robot: {file: ../../../robots/aros.yaml, arm: right}
- task: []
