# Tests of the robot module.
