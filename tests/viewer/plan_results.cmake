# Plans the scenarios the viewer tests read: cmake -DHUMP=… -DSOURCE=… -DOUT=… -P this.
# plan(SCENARIO NAME EXPECTED): hump plan SCENARIO into OUT/NAME.json, exiting with EXPECTED.
function(plan scenario name expected)
  execute_process(COMMAND ${HUMP} plan ${scenario} -o ${OUT}/${name}.json -q RESULT_VARIABLE code)
  if(NOT code EQUAL ${expected})
    message(FATAL_ERROR "hump plan ${scenario} exited with ${code}, expected ${expected}")
  endif()
endfunction()
foreach(name drink_pick pick_place_move)
  plan(${SOURCE}/examples/scenarios/${name}.yaml ${name} 0)
endforeach()
# A (29) retreat: every example task now ends at rest, this one hands the velocity over.
plan(${SOURCE}/tests/data/scenarios/drink_pick_hand_over.yaml drink_pick_hand_over 0)
# A failed movement: the obstacle study's T2O4TN (avoidance off) picks the bottle, then its place
# fails the dense check behind the tall obstacle (exit 3, the result written all the same).
plan(${SOURCE}/examples/scenarios/obstacle_study/T2O4TN.yaml T2O4TN 3)
