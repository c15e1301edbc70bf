# Joint map of a stick-insect hexapod (config/robots/stick_insect.yaml) on 18 MIT-protocol
# motors over three CAN buses: one bus per segment, 6 motors each (docs/hardware.md has the
# bus-load arithmetic: 6 motors at 100 Hz use ~13 % of a 1 Mbit/s bus, 18 would not fit at
# 500 Hz). Angles in rad, velocities in rad/s, gains on the joint side (the bridge divides
# them by gear_ratio^2 for the motor).
protocol: mit
host_id: 0                 # CAN id the motors reply on (AK/Mini-Cheetah default: 0)

# Scaling ranges of the protocol's integers. They differ between motor models and
# firmware versions: copy them from the firmware you flashed, never from another motor.
motor_models:
  ak80_9:                  # CubeMars AK80-9, MIT mode (firmware with P_MAX 12.5)
    position: [-12.5, 12.5]
    velocity: [-50.0, 50.0]
    kp: [0.0, 500.0]
    kd: [0.0, 5.0]
    torque: [-18.0, 18.0]
    temperature_offset: 0  # the 8-byte reply's byte 6 is deg C
  ak70_10:                 # CubeMars AK70-10, MIT mode
    position: [-12.5, 12.5]
    velocity: [-50.0, 50.0]
    kp: [0.0, 500.0]
    kd: [0.0, 5.0]
    torque: [-25.0, 25.0]
    temperature_offset: 0

bridge:
  command_timeout_s: 0.05  # 5 cycles at 100 Hz without a leg command: hold with damping
  passive_timeout_s: 0.5   # 0.5 s without: leave motor mode (the leg goes limp)
  hold_kd: 1.0             # damping while holding [N m s/rad]
  reply_timeout_s: 0.05    # a motor silent this long in motor mode is a fault
  max_temperature_c: 80    # AK series winding limit is ~100 deg C; leave a margin
  contact_load_n: 10       # ground contact above this foot load [N]; half of 12 kg g / 6 feet
  max_tracking_error: 0.3  # the integrated target stays within this of the measured angle
  # A robot with weight: stance targets integrated, the weight carried by feed-forward
  # torque. The compliant stance (targets from the measured angles) gives a stance leg no
  # stiffness and the physical world's robot sinks onto its joint stops; with the
  # feed-forward as well it topples (docs/hardware.md, "Not done yet").
  compliant_stance: false
  gravity_feed_forward: true
  fault_policy: leg        # leg: a motor fault makes its leg safe; robot: every leg
  bus_bitrate_bps: 1000000 # every bus's bitrate (ip link set canN type can bitrate ...): the bridge's load figures and start-up check

joint_defaults:
  direction: 1
  zero_offset: 0.0
  gear_ratio: 1.0
  max_velocity: 6.2        # the swing net's cap (docs/model.md, "Swing net")
  model: ak80_9
  kp: 40.0
  kd: 1.0

joints:
  L1:
    alpha: {bus: can0, motor_id: 1, limits: [-0.6, 1.4]}
    beta: {bus: can0, motor_id: 2, limits: [-1.6, 0.8], model: ak70_10, kp: 60.0}
    gamma: {bus: can0, motor_id: 3, limits: [-1.2, 1.2]}
  L2:
    alpha: {bus: can1, motor_id: 1, limits: [-1.0, 1.0]}
    beta: {bus: can1, motor_id: 2, limits: [-1.6, 0.8], model: ak70_10, kp: 60.0}
    gamma: {bus: can1, motor_id: 3, limits: [-1.2, 1.2]}
  L3:
    alpha: {bus: can2, motor_id: 1, limits: [-1.6, 0.5]}
    beta: {bus: can2, motor_id: 2, limits: [-1.6, 0.8], model: ak70_10, kp: 60.0}
    gamma: {bus: can2, motor_id: 3, limits: [-1.2, 1.2]}
  R1:
    alpha: {bus: can0, motor_id: 4, limits: [-0.6, 1.4]}
    beta: {bus: can0, motor_id: 5, limits: [-1.6, 0.8], model: ak70_10, kp: 60.0, direction: -1}
    gamma: {bus: can0, motor_id: 6, limits: [-1.2, 1.2], direction: -1}
  R2:
    alpha: {bus: can1, motor_id: 4, limits: [-1.0, 1.0]}
    beta: {bus: can1, motor_id: 5, limits: [-1.6, 0.8], model: ak70_10, kp: 60.0, direction: -1}
    gamma: {bus: can1, motor_id: 6, limits: [-1.2, 1.2], direction: -1}
  R3:
    alpha: {bus: can2, motor_id: 4, limits: [-1.6, 0.5]}
    beta: {bus: can2, motor_id: 5, limits: [-1.6, 0.8], model: ak70_10, kp: 60.0, direction: -1}
    gamma: {bus: can2, motor_id: 6, limits: [-1.2, 1.2], direction: -1}
