# One GoogleTest executable per test file, registered with gtest_discover_tests.
# walknet_add_test(<source.cpp> LABELS <labels...> LIBS <targets...> [PROPERTIES <test properties...>])
# LABELS: the class of every test of the file, so that a user can run one class (README,
# "Tests"): `unit` (in one process, no network, seconds), `integration` (real processes
# over real LCM, or the whole closed loop together), `vm` (in user-mode Linux), `behaviour`
# (the walk judged against a claim), plus `root` when the tests need root. Required: a test
# without a class would be in no `ctest -L` selection.
# PROPERTIES go to every discovered test, e.g. RUN_SERIAL TRUE TIMEOUT 120.
# PENDING: names of tests in `source` whose claims do not hold at the current controller
# (named in docs/behaviour.md or docs/controller.md); they carry the label `pending`, which
# ./scripts/test leaves out and ./scripts/test -L pending runs.
function(walknet_add_test source)
  cmake_parse_arguments(arg "" "" "LIBS;PROPERTIES;PENDING;LABELS" ${ARGN})
  get_filename_component(name ${source} NAME_WE)
  if(NOT arg_LABELS)
    message(FATAL_ERROR "walknet_add_test(${source}): give its tests' LABELS (unit, integration, vm, behaviour; root)")
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} GTest::gtest_main GTest::gmock walknet::warnings)
  target_compile_definitions(${name} PRIVATE
    WALKNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    WALKNET_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  # gtest_discover_tests flattens a list in PROPERTIES (LABELS "unit;pending" would make
  # `pending` a property name), so the labels are set by a script of our own that ctest
  # includes after the discovered tests, from the lists of names discovery leaves behind.
  set(labels_script "")
  if(arg_PENDING)
    list(JOIN arg_PENDING ":" pending)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 WORKING_DIRECTORY ${PROJECT_BINARY_DIR} TEST_FILTER "-${pending}"
                         TEST_LIST ${name}_TESTS PROPERTIES ${arg_PROPERTIES})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 WORKING_DIRECTORY ${PROJECT_BINARY_DIR} TEST_FILTER "${pending}"
                         TEST_LIST ${name}_PENDING_TESTS PROPERTIES ${arg_PROPERTIES})
    string(APPEND labels_script
      "foreach(t IN LISTS ${name}_PENDING_TESTS)\n  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"${arg_LABELS};pending\")\nendforeach()\n")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
                         TEST_LIST ${name}_TESTS PROPERTIES ${arg_PROPERTIES})
  endif()
  string(APPEND labels_script
    "foreach(t IN LISTS ${name}_TESTS)\n  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"${arg_LABELS}\")\nendforeach()\n")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake "${labels_script}")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
endfunction()

add_subdirectory(message_bus)
add_subdirectory(kinematics)
add_subdirectory(sim_kinematic)
if(TARGET walknet_sim_mujoco_core)
  add_subdirectory(sim_mujoco)
endif()
add_subdirectory(leg_agent)
add_subdirectory(body_supervisor)
add_subdirectory(hw_bridge)
add_subdirectory(integration)
add_subdirectory(analysis)
add_subdirectory(operations)
add_subdirectory(behaviour)
add_subdirectory(security)
add_subdirectory(robustness)
add_subdirectory(package)
# viewer/ builds walknet_view only where its packages are.
if(TARGET walknet_view)
  add_subdirectory(viewer)
endif()
