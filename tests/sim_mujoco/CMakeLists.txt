# Tests of sim_mujoco, the physical world (docs/simulator.md, "The physical world").
walknet_add_test(mujoco_world_test.cpp LABELS unit LIBS walknet::sim_mujoco_core walknet_mujoco_lib)
walknet_add_test(mujoco_node_test.cpp LABELS unit LIBS walknet::sim_mujoco_core walknet::sim_kinematic_node
                 walknet::scripted_legs walknet::lcm_bus)
# The real leg controllers walk in the physical world (the closed loop in one thread).
walknet_add_test(mujoco_walk_test.cpp LABELS behaviour LIBS walknet::sim_mujoco_core walknet::robustness_core)
