configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in
               ${PROJECT_BINARY_DIR}/include/dcol/core/version.hpp @ONLY)

add_library(dcol SHARED
  nlp/ipopt_solver.cpp
  ocp/phase.cpp
  ocp/problem.cpp
  transcription/mesh.cpp
  transcription/transcription.cpp
  solution/trajectory.cpp
  solution/writers.cpp
  io/json_writer.cpp
  solve.cpp
  io/expression.cpp
)
add_library(dcol::dcol ALIAS dcol)
target_include_directories(dcol PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(dcol PUBLIC cxx_std_17)
target_link_libraries(dcol
  PUBLIC Eigen3::Eigen
  PRIVATE dcol_warnings PkgConfig::IPOPT yaml-cpp)
install(FILES ${PROJECT_BINARY_DIR}/include/dcol/core/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/dcol/core)
