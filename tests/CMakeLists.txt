include(GoogleTest)

# One test executable per component: tests/test_<name>.cpp.
function(dcol_add_test name)
  add_executable(test_${name} test_${name}.cpp ${ARGN})
  target_link_libraries(test_${name} PRIVATE dcol dcol_warnings GTest::gtest_main GTest::gmock)
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  add_dependencies(test_${name} dcol_pardiso)
endfunction()

dcol_add_test(ad)
dcol_add_test(tape)
# Compiled tapes: the sweeps of tape_functions.hpp's functions are written at build time and
# built into the test, which compares them with the interpreter.
add_executable(write_test_tapes write_test_tapes.cpp)
target_link_libraries(write_test_tapes PRIVATE dcol dcol_warnings)
set(test_tape_dir ${CMAKE_CURRENT_BINARY_DIR}/compiled_tapes)
set(test_tapes ${test_tape_dir}/all_operations_tape.cpp ${test_tape_dir}/windows13_tape.cpp
               ${test_tape_dir}/windows27_tape.cpp ${test_tape_dir}/branching_tape.cpp)
add_custom_command(OUTPUT ${test_tapes}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${test_tape_dir}
  COMMAND write_test_tapes ${test_tape_dir}
  DEPENDS write_test_tapes
  COMMENT "Writing the compiled tapes of the test functions")
dcol_add_test(compiled_tape ${test_tapes})
set_source_files_properties(${test_tapes} PROPERTIES COMPILE_OPTIONS -O2)
target_include_directories(test_compiled_tape PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_compiled_tape PRIVATE DCOL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
dcol_add_test(thread_pool)
dcol_add_test(sparse_ldlt)
dcol_add_test(pardiso_interface)
dcol_add_test(factorise_ahead)
target_compile_definitions(test_pardiso_interface PRIVATE
                           DCOL_PARDISO_LIBRARY="$<TARGET_FILE:dcol_pardiso>")
target_link_libraries(test_pardiso_interface PRIVATE ${CMAKE_DL_LIBS})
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
dcol_add_test(shuttle_problems)
dcol_add_test(expression)
# Problem files and the dcol command-line tool (in-process through dcol_cli_core, and the binary).
dcol_add_test(problem_file)
target_compile_definitions(test_problem_file PRIVATE DCOL_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
foreach(t cli cli_fuzz)
  dcol_add_test(${t})
  target_link_libraries(test_${t} PRIVATE dcol_cli_core)
  target_compile_definitions(test_${t} PRIVATE DCOL_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                             DCOL_CLI_BINARY="$<TARGET_FILE:dcol_cli>")
  add_dependencies(test_${t} dcol_cli)
endforeach()
target_link_libraries(test_cli PRIVATE yaml-cpp)
dcol_add_test(svg_plot)
target_link_libraries(test_svg_plot PRIVATE dcol_cli_core)
add_subdirectory(cli)
dcol_add_test(geometry)
dcol_add_test(fcl_distance)
dcol_add_test(body_distance)
dcol_add_test(shuttle_hull)
dcol_add_test(seed_guess)
dcol_add_test(seed_projection)
dcol_add_test(seed_manipulator)
dcol_add_test(planar_obstacles)

# The KKT solver's dense kernels are dcol's own: two factorisations run at once when one is made
# ahead, and a BLAS need not be safe for that (Debian's serial OpenBLAS is not). The libraries
# must not call the BLAS's level 3; unlike the two-thread test, this does not depend on timing.
add_test(NAME kkt_solver_calls_no_blas
         COMMAND sh -c "symbols=$(nm -D --undefined-only \"$1\" \"$2\") && ! printf '%s\\n' \"$symbols\" | grep -E ' (dgemm|dsymm|dsyrk|dsyr2k|dtrmm|dtrsm)_$'"
                 sh $<TARGET_FILE:dcol> $<TARGET_FILE:dcol_pardiso>)

# The exported CMake package, used by a downstream project.
add_test(NAME package_downstream
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/run.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(package_downstream PROPERTIES TIMEOUT 600)
