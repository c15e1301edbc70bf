# Tests of hw_bridge and its actuators (actuator/): the codec, the CAN fake, the firmware
# model, the joint map, the bridge core with fake CAN
# buses and a fake clock, the converters, and (in user-mode Linux with vcan) the programs.
walknet_add_test(mit_motor_codec_test.cpp LABELS unit LIBS walknet::actuator)
# The one firmware model of a motor, which the emulator and the simulator's CAN mode run.
walknet_add_test(motor_firmware_test.cpp LABELS unit LIBS walknet::actuator)
walknet_add_test(hardware_bridge_test.cpp LABELS unit LIBS walknet::hw_bridge_core walknet::kinematics)
walknet_add_test(joint_map_test.cpp LABELS unit LIBS walknet::hw_bridge_core walknet::config_file)
walknet_add_test(bridge_messages_test.cpp LABELS unit LIBS walknet::hw_bridge_messages)
walknet_add_test(fake_can_bus_test.cpp LABELS unit LIBS walknet::actuator)
# The process's cycle (BridgeNode) on memq://, fake CAN and a fake clock.
walknet_add_test(bridge_node_test.cpp LABELS unit LIBS walknet::bridge_rig walknet::lcm_bus walknet::config_file)
# Hostile frames at the codec, the bridge and the emulator (docs/fuzzing.md).
walknet_add_test(hostile_frames_test.cpp LABELS unit LIBS walknet::hw_bridge_core walknet::kinematics walknet::config_file)

# The scripted agents and checks of the hardware-in-the-loop test.
add_executable(hil_driver hil_driver.cpp)
target_link_libraries(hil_driver PRIVATE walknet::hw_bridge_core walknet::lcm_bus walknet::program walknet::config_file CLI11::CLI11
  walknet::warnings)
target_compile_definitions(hil_driver PRIVATE WALKNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(hil_driver PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)

# The checks of the full loop (agents -> hw_bridge -> CAN -> sim_kinematic --io can).
add_executable(hil_loop_checker hil_loop_checker.cpp)
target_link_libraries(hil_loop_checker PRIVATE walknet::hw_bridge_core walknet::lcm_bus walknet::program walknet::config_file CLI11::CLI11
  walknet::warnings)
target_compile_definitions(hil_loop_checker PRIVATE WALKNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(hil_loop_checker PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)

# Boots user-mode Linux with vcan and runs motor_emulator + hw_bridge + hil_driver in it.
add_test(NAME HwBridge.UmlHardwareInTheLoop
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/uml_hil_test.sh $<TARGET_FILE_DIR:hw_bridge> $<TARGET_FILE_DIR:hil_driver>
          ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/tests/hw_bridge_hil uml_hil_init.sh)
set_tests_properties(HwBridge.UmlHardwareInTheLoop PROPERTIES LABELS vm TIMEOUT 480 RUN_SERIAL TRUE)

# The same VM with the whole system walking through CAN: sim_kinematic --io can +
# hw_bridge + body_supervisor + six leg_agent + hil_loop_checker + candump.
add_test(NAME HwBridge.UmlFullLoop
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/uml_hil_test.sh $<TARGET_FILE_DIR:hw_bridge> $<TARGET_FILE_DIR:hil_loop_checker>
          ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/tests/hw_bridge_loop uml_loop_init.sh)
# The world and the bridge in lockstep (the bridge waits for the agents; in user-mode Linux
# their answers take 20-250 ms, longer than a real-time cycle allows): docs/hardware.md.
set_tests_properties(HwBridge.UmlFullLoop PROPERTIES LABELS vm TIMEOUT 480 RUN_SERIAL TRUE)

# sim_kinematic's CAN mode (the world as the robot's motors) and the bridge through it.
walknet_add_test(world_motors_test.cpp LABELS unit LIBS walknet::sim_kinematic_can walknet::bridge_rig walknet::lcm_bus)

# Walking through the bridge in one process (fake CAN, fake clock): the six agents on the
# bridge's sensors, its leg odometry against the world's true body motion.
walknet_add_test(bridge_walk_odometry_test.cpp LABELS unit
  LIBS walknet::sim_kinematic_can walknet::bridge_rig walknet::hw_bridge_messages walknet::leg_agent_node walknet::body_supervisor_node walknet::lcm_bus walknet::config_file)
