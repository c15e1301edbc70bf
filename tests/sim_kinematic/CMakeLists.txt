# Tests of sim_kinematic (docs/simulator.md).
walknet_add_test(kinematic_world_test.cpp LIBS walknet::sim_kinematic_core)
walknet_add_test(world_config_test.cpp LIBS walknet::sim_kinematic_core)
