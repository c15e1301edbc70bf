walknet_add_test(leg_nets_test.cpp LABELS unit LIBS walknet::leg_agent_core)
walknet_add_test(coordination_rules_test.cpp LABELS unit LIBS walknet::leg_agent_core)
walknet_add_test(target_net_test.cpp LABELS unit LIBS walknet::leg_agent_core)
walknet_add_test(leg_agent_node_test.cpp LABELS unit LIBS walknet::leg_agent_node walknet::lcm_bus)
