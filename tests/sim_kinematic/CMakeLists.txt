# Tests of sim_kinematic (docs/simulator.md).
walknet_add_test(kinematic_world_test.cpp LIBS walknet::sim_kinematic_core)
walknet_add_test(world_config_test.cpp LIBS walknet::sim_kinematic_core)
walknet_add_test(sim_messages_test.cpp LIBS walknet::sim_kinematic_messages)
walknet_add_test(sim_node_test.cpp LIBS walknet::sim_kinematic_node walknet::scripted_legs walknet::lcm_bus)
