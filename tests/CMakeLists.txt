# One GoogleTest executable per test file, registered with gtest_discover_tests.
# walknet_add_test(<source.cpp> LIBS <targets...> [PROPERTIES <test properties...>])
# PROPERTIES go to every discovered test, e.g. RUN_SERIAL TRUE TIMEOUT 120.
# PENDING: names of tests in `source` whose claims do not hold at the current controller
# (named in docs/behaviour.md or docs/controller.md); they carry the label `pending`, which
# ./scripts/test leaves out and ./scripts/test -L pending runs.
function(walknet_add_test source)
  cmake_parse_arguments(arg "" "" "LIBS;PROPERTIES;PENDING" ${ARGN})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} GTest::gtest_main GTest::gmock walknet::warnings)
  target_compile_definitions(${name} PRIVATE
    WALKNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    WALKNET_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  if(arg_PENDING)
    list(JOIN arg_PENDING ":" pending)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 WORKING_DIRECTORY ${PROJECT_BINARY_DIR} TEST_FILTER "-${pending}"
                         PROPERTIES ${arg_PROPERTIES} LABELS "")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 WORKING_DIRECTORY ${PROJECT_BINARY_DIR} TEST_FILTER "${pending}"
                         PROPERTIES ${arg_PROPERTIES} LABELS pending)
  elseif(arg_PROPERTIES)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 WORKING_DIRECTORY ${PROJECT_BINARY_DIR} PROPERTIES ${arg_PROPERTIES})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  endif()
endfunction()

add_subdirectory(message_bus)
add_subdirectory(kinematics)
add_subdirectory(sim_kinematic)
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
