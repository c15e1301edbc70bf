# Tests of sim_kinematic (docs/simulator.md).
walknet_add_test(kinematic_world_test.cpp LABELS unit LIBS walknet::sim_kinematic_core)
walknet_add_test(world_config_test.cpp LABELS unit LIBS walknet::sim_kinematic_core)
walknet_add_test(sim_messages_test.cpp LABELS unit LIBS walknet::sim_kinematic_messages)
walknet_add_test(sim_node_test.cpp LABELS unit LIBS walknet::sim_kinematic_node walknet::scripted_legs walknet::lcm_bus)
# Starts the real programs over udpm://239.255.76.67:7791 (prefix SIMDET_).
walknet_add_test(lockstep_determinism_test.cpp LABELS integration LIBS walknet::lcm_bus)
add_dependencies(lockstep_determinism_test sim_kinematic scripted_legs)
walknet_add_test(terrain_test.cpp LABELS unit LIBS walknet::sim_kinematic_core)
