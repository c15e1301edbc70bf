# walknet_view (docs/viewer.md): its pure core and converter (unit), and the page in a real
# headless Chromium, the Foxglove protocol with Foxglove's reference client and the MCAP
# files with the reference reader (integration: real programs, node and Chromium).
walknet_add_test(viewer_core_test.cpp LABELS unit
  LIBS walknet::viewer_node walknet::viewer_core walknet::lcm_bus walknet::config_file)

# The reference clients from npm (committed package-lock.json) into the build tree.
find_program(NODE_EXECUTABLE node)
find_program(CHROMIUM_EXECUTABLE chromium)
if(NOT NODE_EXECUTABLE OR NOT CHROMIUM_EXECUTABLE)
  message(STATUS "walknet_view's browser and protocol tests not built: they need nodejs and chromium (scripts/lib/setup.sh)")
  return()
endif()
set(clients ${PROJECT_BINARY_DIR}/tests/viewer_node)
file(MAKE_DIRECTORY ${clients})  # npm's working directory, before the first build
add_custom_command(OUTPUT ${clients}/node_modules/.package-lock.json
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json ${clients}
  COMMAND ${NPM_EXECUTABLE} ci --no-audit --no-fund --loglevel=error
  WORKING_DIRECTORY ${clients}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "npm ci: puppeteer-core, @foxglove/ws-protocol, @mcap/core for walknet_view's tests")
add_custom_target(walknet_viewer_test_clients ALL DEPENDS ${clients}/node_modules/.package-lock.json)

# Each records a 6 s lockstep walk and replays it to a browser or client (about 20 s);
# alone, so that the frame rate is not measured beside another test's processes.
walknet_add_test(viewer_clients_test.cpp LABELS integration
  LIBS walknet::viewer_core walknet::analysis_log_reader walknet::kinematics walknet::config_file nlohmann_json::nlohmann_json
  PROPERTIES RUN_SERIAL TRUE TIMEOUT 180)
target_compile_definitions(viewer_clients_test PRIVATE
  WALKNET_NODE="${NODE_EXECUTABLE}" WALKNET_VIEWER_NODE_MODULES="${clients}/node_modules")
add_dependencies(viewer_clients_test walknet_viewer_test_clients walknet_view walknet_mcap walknet_walk)
