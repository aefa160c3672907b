# Tests of the browser viewer (viewer/, docs/viewer.md).
# `hump view` with a stand-in bundle: copying, embedding, errors, --serve.
hump_add_test(NAME viewer_cli_test LABEL unit SOURCES test_cmd_view.cpp)
target_link_libraries(viewer_cli_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(viewer_cli_test hump_cli)

# The real page: node's test runner on the JS (kinematics against the C++ palm positions,
# closed forms against the samples) and Playwright in Debian's Chromium. scripts/setup installs
# node, npm and chromium and builds viewer/dist; the tests use nothing from the network. Labels
# `unit` (so scripts/test runs them) and `browser` (ctest -L browser runs only these; -LE
# browser leaves them out).
find_program(HUMP_NODE NAMES node nodejs)
find_program(HUMP_CHROMIUM NAMES chromium chromium-browser)
set(viewer_dir ${PROJECT_SOURCE_DIR}/viewer)
set(out ${CMAKE_CURRENT_BINARY_DIR})
set(results "${out}/drink_pick.json:${out}/pick_place_move.json:${out}/drink_pick_hand_over.json")
set(failed "${out}/T2O4TN.json")  # a result whose last movement failed
if(NOT HUMP_NODE OR NOT HUMP_CHROMIUM)
  # Fail visibly rather than skip: CI must not pass without the browser tests.
  add_test(NAME viewer_browser_tools
    COMMAND sh -c "echo 'node or chromium not found: run scripts/setup, then cmake again' >&2; exit 1")
  set_tests_properties(viewer_browser_tools PROPERTIES LABELS "unit;browser")
  return()
endif()

# Fixture: the results the JS and browser tests read, planned by the hump under test.
add_test(NAME viewer_plan_results
  COMMAND ${CMAKE_COMMAND} -DHUMP=$<TARGET_FILE:hump_cli> -DSOURCE=${PROJECT_SOURCE_DIR}
          -DOUT=${out} -P ${CMAKE_CURRENT_SOURCE_DIR}/plan_results.cmake)
set_tests_properties(viewer_plan_results PROPERTIES FIXTURES_SETUP viewer_results
  LABELS "unit;browser" TIMEOUT 300)

add_test(NAME viewer_js_unit
  COMMAND ${HUMP_NODE} --test tests/unit/kinematics.test.mjs tests/unit/trajectory.test.mjs
          tests/unit/result.test.mjs
  WORKING_DIRECTORY ${viewer_dir})
set_tests_properties(viewer_js_unit PROPERTIES FIXTURES_REQUIRED viewer_results
  LABELS "unit;browser" TIMEOUT 300
  ENVIRONMENT "HUMP_TEST_RESULTS=${results};HUMP_TEST_FAILED=${failed}")

add_test(NAME viewer_browser
  COMMAND ${HUMP_NODE} --test tests/browser/viewer.test.mjs
  WORKING_DIRECTORY ${viewer_dir})
set_tests_properties(viewer_browser PROPERTIES FIXTURES_REQUIRED viewer_results
  LABELS "unit;browser" TIMEOUT 600
  ENVIRONMENT "HUMP_CLI=$<TARGET_FILE:hump_cli>;HUMP_TEST_RESULTS=${results};HUMP_TEST_FAILED=${failed};HUMP_TEST_DIR=${out}/browser;HUMP_CHROMIUM=${HUMP_CHROMIUM}")
