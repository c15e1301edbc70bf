# A project outside walknet, built against an installed walknet with find_package (the
# install test, tests/package/install_test.sh): its own leg controller on the walknet bus.
cmake_minimum_required(VERSION 3.22)
project(walknet_outside_project LANGUAGES CXX)

find_package(walknet 0.1 REQUIRED)

add_executable(step_one_leg step_one_leg.cpp)
target_link_libraries(step_one_leg PRIVATE walknet::leg_agent_messages walknet::lcm_bus)
target_compile_features(step_one_leg PRIVATE cxx_std_17)
