# Operations (issue #7): the supervisor's health monitor, the launcher, faults with real
# processes, walking across network namespaces, the Java decoding of C++ messages.
walknet_add_test(health_monitor_test.cpp LIBS walknet::body_supervisor_core)
walknet_add_test(supervisor_health_test.cpp LIBS walknet::body_supervisor_node walknet::lcm_bus)
