# Tests of the solve module.
