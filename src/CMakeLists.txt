add_library(hump)
add_library(hump::hump ALIAS hump)
target_compile_features(hump PUBLIC cxx_std_20)
target_include_directories(hump PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(hump
  PUBLIC Eigen3::Eigen
  PRIVATE hump_warnings yaml-cpp nlohmann_json::nlohmann_json)
set_target_properties(hump PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Each module lists its own sources (target_sources on `hump`).
foreach(module robot scene trajectory metrics io solve plan gen verify report baselines bench)
  add_subdirectory(${module})
endforeach()
