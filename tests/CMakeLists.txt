find_package(GTest REQUIRED)
include(GoogleTest)

# hump_add_test(NAME <name> LABEL <unit|property|slow> SOURCES <files...>)
# One executable per call; every GoogleTest case becomes a CTest test with the label.
function(hump_add_test)
  cmake_parse_arguments(T "" "NAME;LABEL" "SOURCES" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE hump::hump hump_warnings GTest::gtest GTest::gtest_main)
  target_compile_definitions(${T_NAME} PRIVATE
    HUMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HUMP_CLI_PATH="$<TARGET_FILE:hump_cli>")
  gtest_discover_tests(${T_NAME} PROPERTIES LABELS ${T_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(module robot scene trajectory metrics io cli)
  add_subdirectory(${module})
endforeach()
