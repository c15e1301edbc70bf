#!/bin/sh
# init of the user-mode Linux VM of uml_hil_test.sh for the full loop (PID 1, root = host
# fs, ro): the whole system walks through CAN. sim_kinematic --io can plays the 18 motors
# on can0..can2, hw_bridge drives them, body_supervisor and the six real leg_agent
# processes walk on the bridge's BODY_STATE and LEG_SENSOR_<leg>; hil_loop_checker
# activates, checks, kills the R3 agent and presses the e-stop; candump logs the buses.
# Rates: 10 Hz for the bridge and the world, in lockstep: the world steps one period per
# state request of the bridge, which waits for the agents' answers (user-mode Linux cannot
# deliver them within a real-time cycle; docs/hardware.md, "Testing without hardware").
# BRIDGE_LOG_LEVEL=debug (in the environment of ctest) prints the bridge's per-tick trace
# of the agents' answers and every process's log into the console log.
. "$(dirname "$0")/uml_vm_setup.sh"
URL="udpm://239.255.76.67:7782?ttl=0"
P=LOOP_
MAP="$SRC/tests/hw_bridge/data/joint_map_loop.yaml"
WALK=12
MIN_DISTANCE=0.8

candump -L any > candump.log 2>&1 &
DUMP=$!
"$BIN/sim_kinematic" --io can --mode lockstep --joint-map "$MAP" --rate 10 --lcm-url "$URL" --prefix $P > sim.log 2>&1 &
SIM=$!
"$BIN/hw_bridge" --lockstep --joint-map "$MAP" --rate 10 --lcm-url "$URL" --prefix $P ${BRIDGE_LOG_LEVEL:+--log-level $BRIDGE_LOG_LEVEL} > bridge.log 2>&1 &
BRIDGE=$!
"$BIN/body_supervisor" --lcm-url "$URL" --prefix $P > supervisor.log 2>&1 &
SUPERVISOR=$!
AGENTS=""
for leg in L1 L2 L3 R1 R2 R3; do
  "$BIN/leg_agent" --leg $leg --lcm-url "$URL" --prefix $P > agent_$leg.log 2>&1 &
  AGENTS="$AGENTS $!"
  [ $leg = R3 ] && R3_AGENT=$!
done
# How busy the VM is mid-walk, for the log (user-mode Linux is the bottleneck of this test).
(sleep 10; top -b -n1 | head -22 | sed "s/^/hil: top /") &
"$TESTBIN/hil_loop_checker" --lcm-url "$URL" --prefix $P --joint-map "$MAP" --walk "$WALK" \
  --min-distance "$MIN_DISTANCE" --kill-pid "$R3_AGENT" --kill-leg R3 > checker.log 2>&1
cat checker.log
kill $BRIDGE $SUPERVISOR $AGENTS 2>/dev/null
sleep 0.3
kill $SIM $DUMP 2>/dev/null
sleep 0.3
echo "hil: simulator log:"; tail -n 4 sim.log
echo "hil: bridge log:"; tail -n 6 bridge.log
[ -n "${BRIDGE_LOG_LEVEL:-}" ] && for f in bridge.log agent_*.log supervisor.log sim.log; do sed "s/^/trace $f: /" $f; done
echo "hil: R1 agent log:"; tail -n 3 agent_R1.log
EXITS=$(grep -c "#FFFFFFFFFFFFFFFD" candump.log)
FRAMES=$(wc -l < candump.log)
SECONDS_LOGGED=$(awk 'NR==1{a=substr($1,2)} END{b=substr($1,2); printf "%.1f", b-a}' candump.log)
echo "CANDUMP frames=$FRAMES exit_frames=$EXITS over ${SECONDS_LOGGED} s"
# At least 5 s of 18 commands + 18 replies at 10 Hz (a fifth of the nominal 50 Hz).
[ "$FRAMES" -gt 1800 ] && [ "$EXITS" -ge 18 ] && echo "CANDUMP_OK"
finish
