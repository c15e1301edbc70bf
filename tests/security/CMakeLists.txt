# Hostile input (issue #14): an attacker process against the real system.
add_executable(attacker attacker.cpp)
target_link_libraries(attacker PRIVATE walknet::lcm_bus CLI11::CLI11 walknet::warnings)
set_target_properties(attacker PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)

# About 20 s each, alone (two cores: the flood and eight processes).
walknet_add_test(attack_test.cpp LABELS integration LIBS walknet::lcm_bus nlohmann_json::nlohmann_json
  PROPERTIES RUN_SERIAL TRUE TIMEOUT 120)
add_dependencies(attack_test attacker walknet_launch sim_kinematic leg_agent body_supervisor)
