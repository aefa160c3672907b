# Tests of the trajectory module.
