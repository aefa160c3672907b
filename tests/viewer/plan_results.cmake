# Plans the scenarios the viewer tests read: cmake -DHUMP=… -DSOURCE=… -DOUT=… -P this.
foreach(name drink_pick pick_place_move)
  execute_process(
    COMMAND ${HUMP} plan ${SOURCE}/examples/scenarios/${name}.yaml -o ${OUT}/${name}.json -q
    RESULT_VARIABLE code)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "hump plan ${name}.yaml exited with ${code}")
  endif()
endforeach()
# A (29) retreat: every example task now ends at rest, this one hands the velocity over.
execute_process(
  COMMAND ${HUMP} plan ${SOURCE}/tests/data/scenarios/drink_pick_hand_over.yaml -o ${OUT}/drink_pick_hand_over.json -q
  RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "hump plan drink_pick_hand_over.yaml exited with ${code}")
endif()
# A failed movement: the obstacle study's T2O4TN (avoidance off) picks the bottle, then its place
# fails the dense check behind the tall obstacle (exit 3, the result written all the same).
execute_process(
  COMMAND ${HUMP} plan ${SOURCE}/examples/scenarios/obstacle_study/T2O4TN.yaml -o ${OUT}/T2O4TN.json -q
  RESULT_VARIABLE code)
if(NOT code EQUAL 3)
  message(FATAL_ERROR "hump plan T2O4TN.yaml exited with ${code}, expected 3 (its place fails)")
endif()
