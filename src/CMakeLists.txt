configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in
               ${PROJECT_BINARY_DIR}/include/dcol/core/version.hpp @ONLY)

add_library(dcol SHARED
  nlp/ipopt_solver.cpp
  linalg/sparse_ldlt.cpp
  linalg/kkt_forecast.cpp
  ad/tape_program.cpp
  ad/compiled_tape.cpp
  seed/axis_return.cpp
  seed/circle.cpp
  seed/clearance.cpp
  seed/constrained_return.cpp
  seed/inertia_transform.cpp
  seed/obstacle_shadow.cpp
  seed/pseudo_return.cpp
  seed/return_family.cpp
  seed/trajectory.cpp
  seed/guess.cpp
  seed/projection.cpp
  seed/joint_bounds.cpp
  seed/rest_to_rest.cpp
  models/shuttle_arm.cpp
  models/shuttle_arm_tape.cpp
  models/shuttle_problems.cpp
  models/shuttle_seed.cpp
  ocp/phase.cpp
  ocp/problem.cpp
  transcription/mesh.cpp
  transcription/transcription.cpp
  solution/trajectory.cpp
  solution/adjoints.cpp
  solution/simulation.cpp
  solution/constraint_check.cpp
  solution/report.cpp
  ocp/evaluator.cpp
  solution/writers.cpp
  io/json_writer.cpp
  io/edit_distance.cpp
  solve.cpp
  continuation.cpp
  refine/error_estimates.cpp
  refine/refinement.cpp
  io/expression.cpp
  io/expression_function.cpp
  io/model_registry.cpp
  io/problem_file.cpp
  io/result_file.cpp
  io/trajectory_table.cpp
  geometry/fcl_distance.cpp
  geometry/body_shape.cpp
  geometry/body_distance.cpp
  models/shuttle_hull.cpp
)
add_library(dcol::dcol ALIAS dcol)
# Generated straight-line code (apps/tapes): -O2 vectorises its fixed-length loops as well as -O3
# does, in a fraction of the compile time.
set_source_files_properties(models/shuttle_arm_tape.cpp PROPERTIES COMPILE_OPTIONS -O2)
target_include_directories(dcol PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(dcol PUBLIC cxx_std_17)
target_link_libraries(dcol
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE dcol_warnings PkgConfig::IPOPT yaml-cpp Boost::headers)
# FCL stays private: no public header includes it (geometry/fcl_distance.hpp is a pimpl).
target_link_libraries(dcol PRIVATE fcl)
# SuiteSparse stays private: seed/projection.cpp uses Eigen's CHOLMOD and SPQR support modules.
target_link_libraries(dcol PRIVATE SuiteSparse::spqr SuiteSparse::cholmod SuiteSparse::amd ${CMAKE_DL_LIBS})

# dcol's KKT solver behind Ipopt's loadable Pardiso interface: Ipopt's loader opens
# "libpardiso.so", which is this library's soname (see linalg/pardiso_interface.cpp).
add_library(dcol_pardiso SHARED linalg/pardiso_interface.cpp)
target_link_libraries(dcol_pardiso PRIVATE dcol dcol_warnings)
set_target_properties(dcol_pardiso PROPERTIES NO_SONAME ON)
target_link_options(dcol_pardiso PRIVATE -Wl,-soname,libpardiso.so)
install(FILES ${PROJECT_BINARY_DIR}/include/dcol/core/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/dcol/core)
