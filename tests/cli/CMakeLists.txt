# The dcol binary on every shipped problem file, checking the numbers in result.json against the
# known optima (check_result.cmake). Ranges: the analytic optimum, or for hypersensitive and the
# cart-pole the discrete optimum of the file's grid (the same from the built-in model and from
# expressions, test_problem_file), each to about 1e-7 relative.
#   name | file (under data/problems) | objective low | high | [final time low | high]
set(dcol_cli_cases
  "brachistochrone|brachistochrone.yaml|1.7724538|1.7724539|1.7724538|1.7724539"
  "brachistochrone_expressions|expressions/brachistochrone.yaml|1.7724538|1.7724539|1.7724538|1.7724539"
  "double_integrator_min_time|double_integrator_min_time.yaml|1.9999999|2.0000001|1.9999999|2.0000001"
  "double_integrator_min_time_expressions|expressions/double_integrator_min_time.yaml|1.9999999|2.0000001|1.9999999|2.0000001"
  "double_integrator_min_energy|double_integrator_min_energy.yaml|5.9999999|6.0000001|1|1"
  "double_integrator_min_energy_expressions|expressions/double_integrator_min_energy.yaml|5.9999999|6.0000001|1|1"
  "bryson_denham|bryson_denham.yaml|3.999999|4.000001|1|1"
  "bryson_denham_expressions|expressions/bryson_denham.yaml|3.999999|4.000001|1|1"
  "two_phase_min_time|two_phase_min_time.yaml|1.9999999|2.0000001|1.9999999|2.0000001"
  "two_phase_min_time_expressions|expressions/two_phase_min_time.yaml|1.9999999|2.0000001|1.9999999|2.0000001"
  "hypersensitive|hypersensitive.yaml|3.3622242|3.3622249|10000|10000"
  "hypersensitive_expressions|expressions/hypersensitive.yaml|3.3622242|3.3622249|10000|10000"
  "cart_pole|examples/cart_pole.yaml|58.807572|58.807580|2|2"
  "bryson_denham_continuation|examples/bryson_denham_continuation.yaml|3.999999|4.000001|1|1")
foreach(case IN LISTS dcol_cli_cases)
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 name)
  list(GET fields 1 file)
  list(GET fields 2 low)
  list(GET fields 3 high)
  list(GET fields 4 tf_low)
  list(GET fields 5 tf_high)
  set(plots OFF)
  if(name STREQUAL "brachistochrone" OR name STREQUAL "two_phase_min_time")
    set(plots ON)
  endif()
  add_test(NAME cli_solve_${name}
           COMMAND ${CMAKE_COMMAND} -DDCOL=$<TARGET_FILE:dcol_cli>
                   -DFILE=${PROJECT_SOURCE_DIR}/data/problems/${file}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/results/${name}
                   -DVERSION=${PROJECT_VERSION} -DOBJECTIVE_LOW=${low} -DOBJECTIVE_HIGH=${high}
                   -DTF_LOW=${tf_low} -DTF_HIGH=${tf_high} -DPLOTS=${plots}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_result.cmake)
  set_tests_properties(cli_solve_${name} PROPERTIES TIMEOUT 120)
endforeach()
