#!/bin/sh
# init of the user-mode Linux VM of uml_hil_test.sh (runs as PID 1, root = host fs, ro).
. "$(dirname "$0")/uml_vm_setup.sh"
URL="udpm://239.255.76.67:7781?ttl=0"
P=HIL_
# The bridge's clear messages for a missing and a down interface, on a real CAN stack.
"$BIN/hw_bridge" --joint-map "$SRC/tests/hw_bridge/data/joint_map_missing_bus.yaml" --lcm-url "$URL" > missing.log 2>&1
grep -q "CAN interface can7 does not exist" missing.log && echo "HIL_CHECK missing_interface_message PASS" || { echo "HIL_CHECK missing_interface_message FAIL"; cat missing.log; }
ip link add dev can9 type vcan
"$BIN/hw_bridge" --joint-map "$SRC/tests/hw_bridge/data/joint_map_down_bus.yaml" --lcm-url "$URL" > down.log 2>&1
grep -q "CAN interface can9 is down" down.log && echo "HIL_CHECK down_interface_message PASS" || { echo "HIL_CHECK down_interface_message FAIL"; cat down.log; }

# A standard tool on the same buses, reading the frames to the three motors with id 1 (the
# alpha joints of L1, L2, L3): all 36 frames of a cycle would cost the starved VM as much
# as the bridge's own work.
candump -L any,001:7FF > candump.log 2>&1 &
DUMP=$!
"$BIN/motor_emulator" --joint-map "$SRC/tests/hw_bridge/data/joint_map_hil.yaml" --fail-bus can1 --fail-id 4 --fault error --fault-after 3.0 > emulator.log 2>&1 &
EMU=$!
"$BIN/hw_bridge" --joint-map "$SRC/tests/hw_bridge/data/joint_map_hil.yaml" --rate 50 --lcm-url "$URL" --prefix $P > bridge.log 2>&1 &
BRIDGE=$!
# A host without the key floods the bridge for 2 s — forged activations, e-stop releases,
# leg commands, replays of its own messages, malformed datagrams: it must stay inactive.
sleep 0.5
"$TESTBIN/attacker" --lcm-url "$URL" --prefix $P --duration 2 --rate 1000 > attacker.log 2>&1
if grep -q "motor mode entered" bridge.log || ! kill -0 $BRIDGE 2>/dev/null; then
  echo "HIL_CHECK forged_activation_ignored FAIL"; tail -n 5 bridge.log
else
  echo "HIL_CHECK forged_activation_ignored PASS ($(grep "forged lifecycle activate" attacker.log | tr -s ' '))"
fi
"$TESTBIN/hil_driver" --lcm-url "$URL" --prefix $P --legs L3 --duration 30 > agent_l3.log 2>&1 &
AGENT=$!
sleep 0.2
"$TESTBIN/hil_driver" --lcm-url "$URL" --prefix $P --joint-map "$SRC/tests/hw_bridge/data/joint_map_hil.yaml" --legs L1,L2,R1,R2,R3 --checks --kill $AGENT --duration 5.5 > driver.log 2>&1 &
DRIVER=$!
# The driver's scenario clock starts when the bridge is active and publishing; it kills the
# L3 agent at 2 s of it.
sleep 3.0
# Who used the VM's one CPU so far: user + system ticks (one process: in the VM a fork and
# exec can take a good part of a second).
awk -v names="bridge emulator candump driver all" 'BEGIN { split(names, name) }
  FNR == 1 { n++; print "hil: cpu ticks", name[n], $1 == "cpu" ? $2 + $4 : $14 + $15 }' \
  /proc/$BRIDGE/stat /proc/$EMU/stat /proc/$DUMP/stat /proc/$DRIVER/stat /proc/stat
wait $DRIVER
cat driver.log
kill $BRIDGE $EMU $DUMP 2>/dev/null
wait $BRIDGE $EMU $DUMP 2>/dev/null
echo "hil: bridge log:"; tail -n 12 bridge.log
echo "hil: emulator log:"; tail -n 6 emulator.log
EXITS=$(grep -c "#FFFFFFFFFFFFFFFD" candump.log)
FRAMES=$(wc -l < candump.log)
echo "CANDUMP frames=$FRAMES exit_frames=$EXITS"
# Two frames per motor per cycle for the few seconds in motor mode; an exit frame to each
# of the three at the e-stop at least.
[ "$FRAMES" -gt 100 ] && [ "$EXITS" -ge 3 ] && echo "CANDUMP_OK"
finish
