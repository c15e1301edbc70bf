walknet_add_test(leg_kinematics_test.cpp LABELS unit LIBS walknet::kinematics)
walknet_add_test(body_fit_test.cpp LABELS unit LIBS walknet::kinematics)
walknet_add_test(robot_geometry_test.cpp LABELS unit LIBS walknet::kinematics walknet::config_file)
walknet_add_test(leg_odometry_test.cpp LABELS unit LIBS walknet::kinematics walknet::config_file)
