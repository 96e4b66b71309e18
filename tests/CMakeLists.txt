include(GoogleTest)

# One test executable per component: tests/test_<name>.cpp.
function(dcol_add_test name)
  add_executable(test_${name} test_${name}.cpp ${ARGN})
  target_link_libraries(test_${name} PRIVATE dcol dcol_warnings GTest::gtest_main GTest::gmock)
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

dcol_add_test(ad)
dcol_add_test(seed_return_function)
dcol_add_test(seed_obstacles)
dcol_add_test(spatial)
dcol_add_test(multibody)
dcol_add_test(integrator)
target_link_libraries(test_integrator PRIVATE Boost::headers)
dcol_add_test(shuttle_arm)
target_link_libraries(test_shuttle_arm PRIVATE Boost::headers)
target_compile_definitions(test_shuttle_arm PRIVATE DCOL_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
dcol_add_test(transcription)
dcol_add_test(validation)
dcol_add_test(nlp)
dcol_add_test(solution)
dcol_add_test(adjoints)
dcol_add_test(refinement)
dcol_add_test(continuation)
dcol_add_test(expression)
dcol_add_test(geometry)
dcol_add_test(fcl_distance)

# The exported CMake package, used by a downstream project.
add_test(NAME package_downstream
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/run.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(package_downstream PROPERTIES TIMEOUT 600)
