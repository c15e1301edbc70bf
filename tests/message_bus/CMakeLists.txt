walknet_add_test(lcmtypes_roundtrip_test.cpp LIBS walknet::lcmtypes)
walknet_add_test(channel_table_test.cpp LIBS walknet::lcm_bus)
walknet_add_test(memq_bus_test.cpp LIBS walknet::lcm_bus)

# A second process for the udpm:// test: echoes every supervisor command it hears.
add_executable(bus_echo_peer bus_echo_peer.cpp)
target_link_libraries(bus_echo_peer PRIVATE walknet::lcm_bus walknet::warnings)
set_target_properties(bus_echo_peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
walknet_add_test(udpm_bus_test.cpp LIBS walknet::lcm_bus)
add_dependencies(udpm_bus_test bus_echo_peer)
target_compile_definitions(udpm_bus_test PRIVATE BUS_ECHO_PEER="$<TARGET_FILE:bus_echo_peer>")
walknet_add_test(wire_check_test.cpp LIBS walknet::message_bus)
walknet_add_test(lcm_packet_test.cpp LIBS walknet::message_bus)
walknet_add_test(message_auth_test.cpp LIBS walknet::lcm_bus)
