# What every walknet program's main shares: the bus options on the command line (CLI11),
# the message key applied to the bus, logging, the stop signals, and real-time scheduling
# (--rt-priority, --lock-memory). Only mains link it.
add_library(walknet_program src/process_options.cpp src/realtime.cpp)
target_include_directories(walknet_program PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(walknet_program
  PUBLIC walknet::message_bus CLI11::CLI11
  PRIVATE spdlog::spdlog walknet::warnings)
add_library(walknet::program ALIAS walknet_program)
