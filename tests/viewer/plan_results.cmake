# Plans the scenarios the viewer tests read: cmake -DHUMP=… -DSOURCE=… -DOUT=… -P this.
foreach(name drink_pick pick_place_move)
  execute_process(
    COMMAND ${HUMP} plan ${SOURCE}/examples/scenarios/${name}.yaml -o ${OUT}/${name}.json -q
    RESULT_VARIABLE code)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "hump plan ${name}.yaml exited with ${code}")
  endif()
endforeach()
