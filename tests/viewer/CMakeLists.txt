# walknet_view (docs/viewer.md): its pure core and converter (unit), and the page in a real
# headless Chromium, the Foxglove protocol with Foxglove's reference client and the MCAP
# files with the reference reader (integration: real programs, node and Chromium).
walknet_add_test(viewer_core_test.cpp LABELS unit
  LIBS walknet::viewer_node walknet::viewer_core walknet::lcm_bus walknet::config_file)
