#!/bin/sh
# init of the user-mode Linux VM of scripts/bridge_benchmark (PID 1, root = host fs, ro):
# hw_bridge's CAN cycle on vcan against motor_emulator, scripted agents answering every
# tick, for each "<rate> <can rate>" pair of $SERVO_RATES; the bridge's own timing line
# (CAN cycles per second, how late they started, frames and load per bus) and candump's
# frame count per run. A measurement, not a test: nothing here passes or fails.
. "$(dirname "$0")/uml_vm_setup.sh"
URL="udpm://239.255.76.67:7782?ttl=0"
P=SERVO_
MAP="$SRC/tests/hw_bridge/data/joint_map_hil.yaml"
SECONDS_PER_RUN=${SERVO_SECONDS:-10}
echo "$SERVO_RATES" | tr ',' '\n' | while read -r RATE CAN_RATE; do
  [ -n "$RATE" ] || continue
  candump -L any > candump.log 2>&1 &
  DUMP=$!
  "$BIN/motor_emulator" --joint-map "$MAP" > emulator.log 2>&1 &
  EMU=$!
  "$BIN/hw_bridge" --joint-map "$MAP" --rate "$RATE" --can-rate "$CAN_RATE" --auto-activate --lcm-url "$URL" \
    --prefix $P > bridge.log 2>&1 &
  BRIDGE=$!
  "$TESTBIN/hil_driver" --lcm-url "$URL" --prefix $P --legs L1,L2,L3,R1,R2,R3 --duration "$SECONDS_PER_RUN" \
    > driver.log 2>&1
  kill -INT $BRIDGE; wait $BRIDGE
  kill $EMU $DUMP 2>/dev/null
  sleep 0.2
  FRAMES=$(wc -l < candump.log)
  echo "SERVO rate $RATE can_rate $CAN_RATE: $(grep "CAN cycles, .* ticks:" bridge.log | sed 's/.*\] //')"
  echo "SERVO rate $RATE can_rate $CAN_RATE: candump $FRAMES frames in about $SECONDS_PER_RUN s"
  echo "SERVO rate $RATE can_rate $CAN_RATE: $(grep -c "fault 60" bridge.log) faults raised or cleared; first: $(grep -m1 "fault 60" bridge.log | sed 's/.*\] //')"
done
finish
