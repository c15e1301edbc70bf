#!/bin/sh
# Hardware-in-the-loop test of hw_bridge on a real kernel CAN stack. The kernels of this
# project's machines have no CAN support (socket(AF_CAN) fails and there is no vcan module;
# docs/hardware.md, "Testing without hardware"), so it boots user-mode Linux with the host
# filesystem as root (read-only), loads the CAN modules, creates can0..can2 as vcan buses
# and runs the init script <init> of this directory as PID 1 in it: uml_hil_init.sh
# (motor_emulator, hw_bridge, scripted agents, candump) or uml_loop_init.sh (the whole
# system walking through CAN).
# Usage: uml_hil_test.sh <bin dir> <test bin dir> <source dir> <work dir> <init>
set -eu
BIN=$1 TESTBIN=$2 SRC=$3 WORK=$4 INIT=$5
command -v linux.uml >/dev/null || { echo "linux.uml not found: install the Debian package user-mode-linux"; exit 1; }
MODULES=$(ls -d /usr/lib/uml/modules/*/kernel/net/can 2>/dev/null | head -n1)
[ -n "$MODULES" ] || { echo "no CAN modules under /usr/lib/uml/modules: reinstall user-mode-linux"; exit 1; }
mkdir -p "$WORK"
cat > "$WORK/env.sh" <<ENV
BIN=$BIN
TESTBIN=$TESTBIN
SRC=$SRC
BRIDGE_LOG_LEVEL=${BRIDGE_LOG_LEVEL:-}
ENV
# The guest runs only when the host schedules it: on a loaded 2-core host a VM can stall
# for a second and miss its cycle deadlines, which no check here should forgive. So a run
# is booted up to three times, every failed attempt is reported, and the test fails only
# if all three fail.
attempt=1
while :; do
  LOG="$WORK/console.$attempt.log"
  # Unknown key=value kernel parameters reach init as environment variables.
  timeout 120 linux.uml mem=384M rootfstype=hostfs rootflags=/ ro init="$SRC/tests/hw_bridge/$INIT" \
    WALKNET_HIL_ENV="$WORK/env.sh" con0=fd:0,fd:1 con=null quiet </dev/null >"$LOG" 2>&1 || true
  # linux.uml exits 0 whatever happens inside: the markers say what happened.
  grep -E "HIL_CHECK|HIL_RESULT|CANDUMP|hil:|hil_loop_checker:|sim_kinematic \(CAN\) done" "$LOG" || true
  if ! grep -q "UML_HIL_DONE" "$LOG"; then
    why="the VM did not finish"; tail -n 40 "$LOG"
  elif ! grep -q "HIL_RESULT PASS" "$LOG" || grep -q "HIL_CHECK .* FAIL" "$LOG"; then
    why="HIL checks failed"
  elif ! grep -q "CANDUMP_OK" "$LOG"; then
    why="candump did not see the expected traffic"
  else
    echo "hardware-in-the-loop test passed (attempt $attempt of 3)"
    exit 0
  fi
  echo "attempt $attempt of 3: $why; console log: $LOG"
  [ "$attempt" -lt 3 ] || { echo "hardware-in-the-loop test failed three times"; exit 1; }
  attempt=$((attempt + 1))
done
