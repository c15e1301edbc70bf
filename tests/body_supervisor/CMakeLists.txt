walknet_add_test(setpoint_profile_test.cpp LABELS unit LIBS walknet::body_supervisor_core walknet::config_file)
walknet_add_test(supervisor_node_test.cpp LABELS unit LIBS walknet::body_supervisor_node walknet::lcm_bus)
