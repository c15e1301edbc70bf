# The behaviour scenarios (docs/behaviour.md): the real programs walk each scenario of
# config/scenarios/behaviour/ through scripts/walk --no-build, and the scenario's expect:
# claims are checked against the analyser's summary.json. One ctest per behaviour, label
# `behaviour`; a behaviour that does not emerge yet at the current controller tuning also
# carries `behaviour_pending` (excluded with ctest -LE behaviour_pending) — its test still
# fails honestly when run.
add_executable(behaviour_test behaviour_test.cpp)
target_link_libraries(behaviour_test PRIVATE
  walknet::analysis_core walknet::config_file nlohmann_json::nlohmann_json GTest::gtest_main walknet::warnings)
target_compile_definitions(behaviour_test PRIVATE
  WALKNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  WALKNET_BINARY_DIR="${PROJECT_BINARY_DIR}")
set_target_properties(behaviour_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
# It runs scripts/walk --no-build: the programs of the walk.
add_dependencies(behaviour_test walknet_walk)

# ctest name -> gtest name
set(walknet_behaviours
  speed_sweep:SpeedSweepTetrapodToTripodStanceShortensSwingConstant
  perturbation:PerturbedLegRecoversWithinAboutTwoSteps
  curve_walking:CurveWalkingFollowsTheYawReference
  obstacle:StepsOverAnObstacleHigherThanTheBodyClearance
  injured_leg:KeepsWalkingWithHalfATibia
  compliant_substrate:KeepsWalkingOnACompliantSubstrate
  fall_and_righting:FallsWithThreeTarsiClampedAndStandsUpAgain
  standing_and_starting:WalkingOnStartsTheWalkFromStanding
  pull:NoWalkingBackwardsAfterAPullWithThePositiveFeedbackOn
  changed_geometry:WalksWithLongerSegmentsAndAxisErrors)
# In the physical world (where sim_mujoco is built): the behaviours that hold there.
if(TARGET sim_mujoco)
  add_dependencies(behaviour_test sim_mujoco)
  list(APPEND walknet_behaviours
    physical.speeds:WalksFromTheSlowWaveToTheMediumSpeed
    physical.curve_walking:CurveWalkingFollowsTheYawReference
    physical.injured_leg:KeepsWalkingWithHalfATibia
    physical.compliant_substrate:KeepsWalkingOnACompliantSubstrate
    physical.standing_and_starting:WalkingOnStartsTheWalkFromStanding
    physical.changed_geometry:WalksWithLongerSegmentsAndAxisErrors)
endif()
# Behaviours that do not emerge yet at the current controller tuning (measured, see the
# report in docs/behaviour.md); remove a name here once its test passes.
set(walknet_behaviours_pending)

foreach(entry ${walknet_behaviours})
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 behaviour)
  list(GET parts 1 gtest_name)
  set(suite Behaviour)
  if(behaviour MATCHES "^physical\\.")
    set(suite BehaviourPhysical)
  endif()
  add_test(NAME behaviour.${behaviour}
    COMMAND behaviour_test --gtest_filter=${suite}.${gtest_name}
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  set(labels behaviour)
  if(behaviour IN_LIST walknet_behaviours_pending)
    list(APPEND labels behaviour_pending)
  endif()
  # Nine processes per run on a shared machine: one behaviour at a time.
  set_tests_properties(behaviour.${behaviour} PROPERTIES LABELS "${labels}" RUN_SERIAL TRUE TIMEOUT 400)
endforeach()
