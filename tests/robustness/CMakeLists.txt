# The robustness benchmark (docs/robustness.md): its parts in one process, the programs
# against the in-process loop for a sample of episodes, and the CI-sized run.
walknet_add_test(robustness_test.cpp LABELS unit LIBS walknet::robustness_core walknet::config_file)
# Nine processes per episode: one at a time.
walknet_add_test(robustness_programs_test.cpp LABELS integration LIBS walknet::robustness_core walknet::analysis_core
  PROPERTIES RUN_SERIAL TRUE TIMEOUT 300)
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
set_tests_properties(robustness.ci_terrain_guard PROPERTIES LABELS "behaviour;robustness" RUN_SERIAL TRUE TIMEOUT 600)
add_test(NAME robustness.ci_held_gait_guard COMMAND robustness_ci_test --gtest_filter=RobustnessCi.HeldReferenceGaitGuard)
set_tests_properties(robustness.ci_held_gait_guard PROPERTIES LABELS "behaviour;robustness" RUN_SERIAL TRUE TIMEOUT 600)
add_test(NAME robustness.ci_held_issue_targets COMMAND robustness_ci_test --gtest_filter=RobustnessCi.HeldReferenceIssueTargets)
set_tests_properties(robustness.ci_held_issue_targets PROPERTIES LABELS "behaviour;robustness;robustness_pending" RUN_SERIAL TRUE TIMEOUT 600)
add_test(NAME robustness.ci_issue_targets COMMAND robustness_ci_test --gtest_filter=RobustnessCi.IssueTargets)
set_tests_properties(robustness.ci_regression_guard PROPERTIES LABELS "behaviour;robustness" RUN_SERIAL TRUE TIMEOUT 600)
set_tests_properties(robustness.ci_issue_targets PROPERTIES LABELS "behaviour;robustness;robustness_pending" RUN_SERIAL TRUE TIMEOUT 600)
# The terrain scenarios of config/scenarios/ in the closed loop (issue #13), one test per
# scenario and way of walking it; those whose claim does not hold yet are pending.
add_executable(terrain_scenarios_test terrain_scenarios_test.cpp)
target_link_libraries(terrain_scenarios_test PRIVATE walknet::robustness_core GTest::gtest_main walknet::warnings)
target_compile_definitions(terrain_scenarios_test PRIVATE WALKNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(terrain_scenarios_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
set(walknet_terrain_scenarios StepUpOf10cmStraight StepDownOf10cmStraight StepUpOf15cmStraight StepDownOf15cmStraight
  PlatformOf10cmStraight GapOf10cmStraight TilesOf5cmStraight RampUpOf15DegreesStraight RampDownOf15DegreesStraight
  AcrossASlopeOf15DegreesStraight StepUpOf10cmTurning StepDownOf10cmTurning StepUpOf15cmTurning PlatformOf10cmTurning
  RampUpOf15DegreesTurning)
# StepUpOf15cmStraight, pending since a leg that carries little no longer lowered the body
# (it stopped before the edge at 0.1 and 0.2 m/s), holds since the height correction
# saturates (stance.max_height_error, 2026-12-25). PlatformOf10cmStraight (it fell once at
# 0.3 m/s) holds since the ninth tuning and the world's lift-off by rate (2026-12-20).
# AcrossASlopeOf15DegreesStraight holds since the legs calibrate their height against the
# plane of the feet instead of body_height (2026-12-25).
set(walknet_terrain_scenarios_pending StepDownOf15cmStraight RampUpOf15DegreesTurning
  StepUpOf10cmTurning StepDownOf10cmTurning StepUpOf15cmTurning PlatformOf10cmTurning)
foreach(name ${walknet_terrain_scenarios})
  add_test(NAME terrain.${name} COMMAND terrain_scenarios_test --gtest_filter=TerrainScenarios.${name})
  set(labels behaviour robustness)
  if(name IN_LIST walknet_terrain_scenarios_pending)
    list(APPEND labels robustness_pending)
  endif()
  set_tests_properties(terrain.${name} PROPERTIES LABELS "${labels}" TIMEOUT 300)
endforeach()
