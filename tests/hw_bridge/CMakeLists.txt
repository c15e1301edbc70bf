# Tests of hw_bridge: the codec, the CAN fake, the joint map, the bridge core with fake CAN
# buses and a fake clock, the converters, and (in user-mode Linux with vcan) the programs.
walknet_add_test(mit_motor_codec_test.cpp LIBS walknet::motor_codec)
walknet_add_test(hardware_bridge_test.cpp LIBS walknet::hw_bridge_core walknet::kinematics)
