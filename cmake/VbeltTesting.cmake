# vbelt_add_gtest_dir(<label> <dir>): one GoogleTest executable per folder of
# test_*.cpp files (tests/<label>/<area>/), registered with ctest under <label>.
function(vbelt_add_gtest_dir label dir)
  file(GLOB sources CONFIGURE_DEPENDS "${dir}/test_*.cpp")
  if(NOT sources)
    return()
  endif()
  get_filename_component(area "${dir}" NAME)
  set(target "${label}_${area}")
  add_executable(${target} ${sources})
  # Tests may call the third-party libraries directly (smoke tests, bare-solve references).
  target_link_libraries(${target} PRIVATE vbelt::vbelt GTest::gtest_main CHOLMOD::CHOLMOD
    SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixsparse SUNDIALS::sunlinsolklu yaml-cpp
    nlohmann_json::nlohmann_json)
  target_compile_definitions(${target} PRIVATE
    VBELT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VBELT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  vbelt_project_warnings(${target})
  gtest_discover_tests(${target}
    TEST_PREFIX "${label}/${area}/"
    PROPERTIES LABELS ${label}
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
    DISCOVERY_TIMEOUT 60)
endfunction()
