# One GoogleTest binary per test file.
set(NEUROACTION_MOEA_TESTS
  algorithm_registry_test
  cli_test
  front_quality_test
  hype_test
  initial_population_test
  moead_test
  moeadd_test
  nsga2_test
  nsga2_zdt_hypervolume_test
  nsga3_test
  problems_test
  reference_directions_test
  remeasure_test
  save_restore_test
  variation_test
)
foreach(test_name ${NEUROACTION_MOEA_TESTS})
  neuroaction_test(moea_${test_name} SOURCES ${test_name}.cc LIBS neuroaction_moea neuroaction_metrics)
endforeach()
add_dependencies(moea_cli_test neuroaction)
