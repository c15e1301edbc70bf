# The first walk builds target walknet_walk only (scripts/walk): it must hold every program
# the walk starts.
get_target_property(walk_programs walknet_walk MANUALLY_ADDED_DEPENDENCIES)
add_test(NAME package.walk_builds_what_it_runs
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/walk_targets_test.sh ${PROJECT_SOURCE_DIR}/scripts/walk ${walk_programs})
set_tests_properties(package.walk_builds_what_it_runs PROPERTIES LABELS unit)

# The package (issue 17): cmake --install into a fresh prefix and a project outside walknet
# built against it with find_package(walknet); the .deb from CPack unpacked, its programs
# walking. Both need every installed target built (the default build does that).
if(WALKNET_TYPES_JAR)
  set(types_jar_built ON)
else()
  set(types_jar_built OFF)
endif()
add_test(NAME package.install_and_build_against
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_BINARY_DIR}/tests/install_test
          ${types_jar_built})
# A configure, a build of one small program and a copy of the tree: about a minute.
set_tests_properties(package.install_and_build_against PROPERTIES LABELS integration TIMEOUT 300)

# The .deb: cpack, then nine processes walking 10 s in lockstep and the shipped deployment
# for 6 s; alone, like the other multi-process tests.
add_test(NAME package.deb_installs_and_walks
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_BINARY_DIR}/tests/deb_test
          ${PROJECT_VERSION})
set_tests_properties(package.deb_installs_and_walks PROPERTIES LABELS integration RUN_SERIAL TRUE TIMEOUT 400)
