# actuator: the joint actuators as both sides of the wire see them, shared by the hardware
# bridge and the simulator's CAN mode. The CanBus interface with SocketCAN and an
# in-process fake, the MIT protocol behind MotorCodec, the joint map (joint <-> motor), the
# one firmware model of a motor (MotorFirmware) and the emulator that runs it on a shaft
# with inertia. Pure apart from SocketCanBus's socket; no LCM.
add_library(walknet_actuator
  src/can_frame.cpp
  src/fake_can_bus.cpp
  src/socket_can_bus.cpp
  src/mit_motor_codec.cpp
  src/joint_map.cpp
  src/motor_firmware.cpp
  src/motor_emulator.cpp)
target_include_directories(walknet_actuator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(walknet_actuator
  PUBLIC walknet::kinematics walknet::legs
  PRIVATE walknet::config_file walknet::warnings)
target_compile_features(walknet_actuator PUBLIC cxx_std_17)
add_library(walknet::actuator ALIAS walknet_actuator)
