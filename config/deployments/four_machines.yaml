# A robot spread over four machines on one subnet: the agents of each side on their own
# computer, the middle legs on a third, the simulator and the supervisor on the machine
# that runs the launcher. Edit the ssh destinations; every machine needs the same build at
# bin_dir (or its own bin_dir below), passwordless ssh (keys) from here, and a firewall
# that lets UDP to 239.255.76.67:7667 in (docs/operations.md).
#   build/bin/walknet_launch config/deployments/four_machines.yaml --dry-run   # the commands
#   build/bin/walknet_launch config/deployments/four_machines.yaml             # run
# ttl=1: multicast crosses the switch but no router.
lcm_url: "udpm://239.255.76.67:7667?ttl=1"
prefix: HEX1_
# Every message is signed with a key made for this launch (docs/security.md); a key
# file of your own: key: /path/to/file (walknet_keygen makes one); no key: key: none.
key: fresh
hosts:
  brain: {local: true}
  front: {ssh: walknet@legs-front.local, bin_dir: /opt/walknet/bin}
  middle: {ssh: walknet@legs-middle.local, bin_dir: /opt/walknet/bin}
  hind: {ssh: walknet@legs-hind.local, bin_dir: /opt/walknet/bin, ssh_options: [-p, "2222"]}
processes:
  - {name: body_supervisor, host: brain, program: body_supervisor, args: [--v-ref, "0.2"]}
  - {name: leg_agent_L1, host: front, program: leg_agent, args: [--leg, L1], restart: on-failure}
  - {name: leg_agent_R1, host: front, program: leg_agent, args: [--leg, R1], restart: on-failure}
  - {name: leg_agent_L2, host: middle, program: leg_agent, args: [--leg, L2], restart: on-failure}
  - {name: leg_agent_R2, host: middle, program: leg_agent, args: [--leg, R2], restart: on-failure}
  - {name: leg_agent_L3, host: hind, program: leg_agent, args: [--leg, L3], restart: on-failure}
  - {name: leg_agent_R3, host: hind, program: leg_agent, args: [--leg, R3], restart: on-failure}
  - {name: sim_kinematic, host: brain, program: sim_kinematic, args: [--mode, realtime, --hold-stance-ticks, "3"], start_delay: 2.0}
  - {name: recorder, host: brain, program: walknet_record, args: [run.lcmlog], bus: url}   # records every robot on the URL
