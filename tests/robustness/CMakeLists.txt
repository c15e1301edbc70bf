# The robustness benchmark (docs/robustness.md): its parts in one process, the programs
# against the in-process loop for a sample of episodes, and the CI-sized run.
walknet_add_test(robustness_test.cpp LIBS walknet::robustness_core walknet::config_file)
# Nine processes per episode: one at a time.
walknet_add_test(robustness_programs_test.cpp LIBS walknet::robustness_core walknet::analysis_core
  PROPERTIES RUN_SERIAL TRUE TIMEOUT 300 LABELS integration)
add_dependencies(robustness_programs_test sim_kinematic leg_agent body_supervisor walknet_analyse walknet_record walknet_keygen)
# The CI-sized benchmark: a regression guard at today's figures, and the issue's targets,
# which do not hold yet (label robustness_pending: left out of ./scripts/test, run with
# ./scripts/test -L pending).
add_executable(robustness_ci_test robustness_ci_test.cpp)
target_link_libraries(robustness_ci_test PRIVATE walknet::robustness_core GTest::gtest_main walknet::warnings)
target_compile_definitions(robustness_ci_test PRIVATE WALKNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(robustness_ci_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_test(NAME robustness.ci_regression_guard COMMAND robustness_ci_test --gtest_filter=RobustnessCi.RegressionGuard)
add_test(NAME robustness.ci_terrain_guard COMMAND robustness_ci_test --gtest_filter=RobustnessCi.TerrainRegressionGuard)
set_tests_properties(robustness.ci_terrain_guard PROPERTIES LABELS robustness RUN_SERIAL TRUE TIMEOUT 600)
add_test(NAME robustness.ci_issue_targets COMMAND robustness_ci_test --gtest_filter=RobustnessCi.IssueTargets)
set_tests_properties(robustness.ci_regression_guard PROPERTIES LABELS robustness RUN_SERIAL TRUE TIMEOUT 600)
set_tests_properties(robustness.ci_issue_targets PROPERTIES LABELS "robustness;robustness_pending" RUN_SERIAL TRUE TIMEOUT 600)
