# Leg identities and the neighbour topology of the coordination rules (header only).
add_library(walknet_legs INTERFACE)
target_include_directories(walknet_legs INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(walknet_legs INTERFACE cxx_std_17)
add_library(walknet::legs ALIAS walknet_legs)
