# Everything on this machine: the simulator, the supervisor and the six agents as separate
# processes. Start:  build/bin/walknet_launch config/deployments/one_machine.yaml
# ttl=0 keeps the multicast on this host (docs/operations.md, "Multicast and TTL").
lcm_url: "udpm://239.255.76.67:7667?ttl=0"
prefix: HEX1_
# Every message is signed with a key made for this launch (docs/security.md); a key
# file of your own: key: /path/to/file (walknet_keygen makes one); no key: key: none.
key: fresh
hosts:
  here: {local: true}
processes:
  - {name: body_supervisor, host: here, program: body_supervisor, args: [--v-ref, "0.2", --min-legs, "6"]}
  - {name: leg_agent_L1, host: here, program: leg_agent, args: [--leg, L1], restart: on-failure}
  - {name: leg_agent_L2, host: here, program: leg_agent, args: [--leg, L2], restart: on-failure}
  - {name: leg_agent_L3, host: here, program: leg_agent, args: [--leg, L3], restart: on-failure}
  - {name: leg_agent_R1, host: here, program: leg_agent, args: [--leg, R1], restart: on-failure}
  - {name: leg_agent_R2, host: here, program: leg_agent, args: [--leg, R2], restart: on-failure}
  - {name: leg_agent_R3, host: here, program: leg_agent, args: [--leg, R3], restart: on-failure}
  # Realtime: 100 Hz on the wall clock, the mode for distributed runs.
  - {name: sim_kinematic, host: here, program: sim_kinematic, args: [--mode, realtime], start_delay: 1.0}
