# Scenario file with nothing but comments.
# task: [a commented-out task]
