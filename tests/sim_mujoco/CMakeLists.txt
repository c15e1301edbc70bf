# Tests of sim_mujoco, the physical world (docs/simulator.md, "The physical world").
walknet_add_test(mujoco_world_test.cpp LABELS unit LIBS walknet::sim_mujoco_core walknet_mujoco_lib)
walknet_add_test(mujoco_node_test.cpp LABELS unit LIBS walknet::sim_mujoco_core walknet::sim_kinematic_node
                 walknet::scripted_legs walknet::lcm_bus)
# The real leg controllers walk in the physical world (the closed loop in one thread).
walknet_add_test(mujoco_walk_test.cpp LABELS behaviour LIBS walknet::sim_mujoco_core walknet::robustness_core)
# Starts the real sim_mujoco (and scripted_legs over udpm://239.255.76.67:7792, prefix SIMMJ_).
walknet_add_test(mujoco_program_test.cpp LABELS integration LIBS walknet::lcm_bus)
add_dependencies(mujoco_program_test sim_mujoco scripted_legs)
# The node harness both worlds' node tests share.
target_include_directories(mujoco_node_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/sim_kinematic)
# The CAN mode: the physical world behind WorldMotors on fake CAN buses.
walknet_add_test(mujoco_motors_test.cpp LABELS unit LIBS walknet::sim_mujoco_can walknet::config_file)
