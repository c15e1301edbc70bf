#!/usr/bin/env bash
# The install test: cmake --install of the build tree into a fresh prefix; the installed
# programs find their config there; a project outside walknet (outside_project/) is
# configured with find_package(walknet), built against the prefix, and run.
# Usage: install_test.sh BUILD_DIR WORK_DIR TYPES_JAR_BUILT(ON|OFF)
set -euo pipefail
build="$1"
work="$2"
jar_built="$3"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
fail() { echo "install_test: $*" >&2; exit 1; }

rm -rf "$work"
mkdir -p "$work"
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" >"$work/install.log" 2>&1 || { cat "$work/install.log" >&2; fail "cmake --install failed"; }

for path in bin/leg_agent bin/sim_kinematic bin/body_supervisor bin/walknet_launch bin/hw_bridge \
            lib/cmake/walknet/walknetConfig.cmake lib/cmake/walknet/walknetConfigVersion.cmake \
            lib/cmake/walknet/walknetTargets.cmake include/walknet/leg_agent/leg_controller.hpp \
            include/walknet/leg_command_t.hpp share/walknet/lcmtypes/leg_command_t.lcm \
            share/walknet/config/controller.yaml share/walknet/config/robots/stick_insect.yaml \
            share/walknet/config/scenarios/flat.yaml share/walknet/config/deployments/one_machine.yaml \
            share/walknet/config/hardware/joint_map.yaml share/doc/walknet/operations.md; do
  [ -e "$prefix/$path" ] || fail "not installed: $prefix/$path"
done
if [ "$jar_built" = ON ]; then
  [ -f "$prefix/share/java/walknet_lcmtypes.jar" ] || fail "not installed: the types jar (share/java/walknet_lcmtypes.jar)"
fi

# The installed programs' defaults are the installed files, not the source tree's.
"$prefix/bin/leg_agent" --help | grep -q "$prefix/share/walknet/config/controller.yaml" ||
  fail "leg_agent --help does not name $prefix/share/walknet/config/controller.yaml as its default"
"$prefix/bin/sim_kinematic" --help | grep -q "$prefix/share/walknet/config/robots/stick_insect.yaml" ||
  fail "sim_kinematic --help does not name the installed robot as its default"

cmake -S "$here/outside_project" -B "$work/outside_build" -DCMAKE_PREFIX_PATH="$prefix" >"$work/outside.configure.log" 2>&1 ||
  { cat "$work/outside.configure.log" >&2; fail "configuring the outside project with find_package(walknet) failed"; }
cmake --build "$work/outside_build" >"$work/outside.build.log" 2>&1 ||
  { cat "$work/outside.build.log" >&2; fail "building the outside project against the installed walknet failed"; }
"$work/outside_build/step_one_leg" "$prefix/share/walknet/config" || fail "the outside project's step_one_leg failed"
# Passed: the folder (a whole installed tree) is kept only when a check fails, to look into.
rm -rf "$work"
