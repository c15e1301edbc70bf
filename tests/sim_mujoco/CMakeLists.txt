# Tests of sim_mujoco, the physical world (docs/simulator.md, "The physical world").
walknet_add_test(mujoco_world_test.cpp LABELS unit LIBS walknet::sim_mujoco_core walknet_mujoco_lib)
walknet_add_test(mujoco_terrain_test.cpp LABELS unit LIBS walknet::sim_mujoco_core)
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
# The bridge through the physical world in one process: hw_bridge's node, the six agents and
# the supervisor walk MujocoWorld behind WorldMotors (bridge_walk.hpp, fake CAN, fake clock).
walknet_add_test(mujoco_bridge_walk_test.cpp LABELS unit
  LIBS walknet::sim_mujoco_can walknet::bridge_rig walknet::hw_bridge_messages walknet::leg_agent_node
       walknet::body_supervisor_node walknet::lcm_bus walknet::config_file)
target_include_directories(mujoco_bridge_walk_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/hw_bridge)
