# The CLI layer is a static library so that tests can run the commands in-process; the `dcol`
# binary is its main().
add_library(dcol_cli_core STATIC
  cli.cpp
  common.cpp
  solve_command.cpp
  sweep_command.cpp
  seed_command.cpp
  route.cpp
  check_command.cpp
  plot_command.cpp
  simulate_command.cpp
  output.cpp
  plot.cpp
  svg_plot.cpp
  derivative_check.cpp
)
target_include_directories(dcol_cli_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dcol_cli_core PUBLIC dcol PRIVATE dcol_warnings Boost::headers)
# The sweep summary reads the members' result.json files.
target_link_libraries(dcol_cli_core PRIVATE yaml-cpp)

add_executable(dcol_cli main.cpp)
set_target_properties(dcol_cli PROPERTIES OUTPUT_NAME dcol)
target_link_libraries(dcol_cli PRIVATE dcol_cli_core dcol_warnings)
# Solves that choose dcol's KKT solver open this library at run time.
add_dependencies(dcol_cli dcol_pardiso)
