# The live view (docs/viewer.md): a pure core (the robots' frames from the forward
# kinematics, the terrain, the Foxglove WebSocket protocol, JSON of every message type;
# no LCM, no socket), its message converter on an injected MessageBus, the web transport
# (websocketpp on standalone asio), walknet_view, and the page with three.js from npm.
find_path(WEBSOCKETPP_INCLUDE_DIR websocketpp/server.hpp)
find_path(ASIO_INCLUDE_DIR asio.hpp)
find_program(NPM_EXECUTABLE npm)
if(NOT WEBSOCKETPP_INCLUDE_DIR OR NOT ASIO_INCLUDE_DIR OR NOT NPM_EXECUTABLE)
  message(STATUS "walknet_view not built: it needs libwebsocketpp-dev, libasio-dev and npm (scripts/lib/setup.sh installs them)")
  return()
endif()

add_library(walknet_viewer_core
  src/json_message.cpp
  src/robot_view.cpp
  src/terrain_view.cpp
  src/scene.cpp
  src/foxglove_hub.cpp
  src/static_files.cpp
  src/log_replay.cpp
  src/mcap_writer.cpp)
target_include_directories(walknet_viewer_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(walknet_viewer_core
  PUBLIC walknet::kinematics walknet::scenario walknet::analysis_core walknet::analysis_log_reader walknet::message_bus
         walknet::clock nlohmann_json::nlohmann_json Eigen3::Eigen
  PRIVATE walknet::sim_kinematic_core walknet::warnings)
add_library(walknet::viewer_core ALIAS walknet_viewer_core)

add_library(walknet_viewer_node src/view_node.cpp)
target_link_libraries(walknet_viewer_node
  PUBLIC walknet::viewer_core walknet::message_bus
  PRIVATE walknet::analysis_messages walknet::warnings)
add_library(walknet::viewer_node ALIAS walknet_viewer_node)

add_library(walknet_viewer_web src/web_server.cpp)
target_include_directories(walknet_viewer_web SYSTEM PRIVATE ${WEBSOCKETPP_INCLUDE_DIR} ${ASIO_INCLUDE_DIR})
target_compile_definitions(walknet_viewer_web PRIVATE ASIO_STANDALONE _WEBSOCKETPP_CPP11_STL_)
target_link_libraries(walknet_viewer_web PUBLIC walknet::viewer_core PRIVATE Threads::Threads walknet::warnings)
add_library(walknet::viewer_web ALIAS walknet_viewer_web)

add_executable(walknet_view app/view_main.cpp)
target_link_libraries(walknet_view PRIVATE
  walknet::viewer_node walknet::viewer_web walknet::lcm_bus walknet::program walknet::config_file
  CLI11::CLI11 spdlog::spdlog walknet::warnings)

add_executable(walknet_mcap app/mcap_main.cpp)
target_link_libraries(walknet_mcap PRIVATE
  walknet::viewer_node walknet::lcm_bus walknet::program walknet::config_file CLI11::CLI11 spdlog::spdlog walknet::warnings)

# The page, laid out where walknet_view looks (<bin>/../share/walknet/viewer), with three.js
# installed there by npm ci from the committed package-lock.json: nothing is fetched at
# run time. npm reaches the registry only when the lock file changes.
set(web_root ${PROJECT_BINARY_DIR}/${WALKNET_INSTALL_DATADIR}/viewer)
file(MAKE_DIRECTORY ${web_root})  # npm's working directory, before the first build
set(web_sources index.html view.js package.json package-lock.json)
set(web_copies "")
foreach(f IN LISTS web_sources)
  add_custom_command(OUTPUT ${web_root}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/web/${f} ${web_root}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/${f})
  list(APPEND web_copies ${web_root}/${f})
endforeach()
add_custom_command(OUTPUT ${web_root}/node_modules/three/build/three.module.js
  COMMAND ${NPM_EXECUTABLE} ci --omit=dev --no-audit --no-fund --loglevel=error
  COMMAND ${CMAKE_COMMAND} -E touch ${web_root}/node_modules/three/build/three.module.js
  WORKING_DIRECTORY ${web_root}
  DEPENDS ${web_root}/package.json ${web_root}/package-lock.json
  COMMENT "npm ci: three.js for walknet_view's page")
add_custom_target(walknet_view_page ALL DEPENDS ${web_copies} ${web_root}/node_modules/three/build/three.module.js)
add_dependencies(walknet_view walknet_view_page)
