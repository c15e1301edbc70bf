#include "walknet/robustness/closed_loop.hpp"

#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include "walknet/analysis/message_conversion.hpp"
#include "walknet/leg_agent/leg_controller.hpp"
#include "walknet/leg_agent/messages.hpp"
#include "walknet/sim_kinematic/sim_messages.hpp"

namespace walknet::robustness {
namespace {

supervisor_command_t supervisorCommand(const SetpointProfile& profile, double t, std::int64_t tick,
                                       std::int64_t utime, std::int64_t seq) {
  const Setpoint& s = profile.at(t);
  supervisor_command_t c{};
  c.utime = utime;
  c.seq = seq;
  c.tick = tick;
  c.walking_on = s.walking_on;
  c.v_ref = s.v_ref;
  c.yaw_rate_ref = s.yaw_rate_ref;
  return c;
}

// The converters reject only malformed messages; the loop's own never are.
template <typename T>
T accepted(std::optional<T> value, const std::string& why) {
  if (!value) throw std::logic_error("the closed loop made a message its converter rejects: " + why);
  return *value;
}

}  // namespace

analysis::RunRecord runClosedLoop(const ClosedLoopSetup& setup, const std::function<void(const World&)>& observe) {
  const std::unique_ptr<World> world = setup.make_world ? setup.make_world(setup.world_robot, setup.world)
                                                        : std::make_unique<KinematicWorld>(setup.world_robot, setup.world);
  return runClosedLoopIn(*world, setup, observe);
}

analysis::RunRecord runClosedLoopIn(World& world, const ClosedLoopSetup& setup,
                                    const std::function<void(const World&)>& observe) {
  std::vector<LegController> legs;
  for (LegId leg : kAllLegs)
    legs.emplace_back(setup.controller_robot.leg(leg), setup.parameters, setup.target_nets.for_leg[index(leg)]);

  analysis::RunRecordBuilder record;
  std::int64_t seq = 0;
  // A supervisor that starts before the world sends free-running commands (tick -1); the
  // agents' first tick uses one of them.
  supervisor_command_t previous_command = supervisorCommand(setup.profile, 0.0, -1, 0, ++seq);
  record.addSupervisor(analysis::toSupervisorSample(previous_command, std::numeric_limits<std::int64_t>::min()));
  std::array<std::optional<leg_coordination_t>, kLegCount> previous_coordination;
  std::array<leg_coordination_t, kLegCount> coordination;
  std::array<std::int64_t, kLegCount> heartbeat{};
  std::optional<std::int64_t> previous_utime;
  std::string why;

  for (;;) {
    const std::int64_t k = world.tick();
    const std::int64_t utime = simUtime(k, world.config().dt);
    body_state_t body = toBodyStateMessage(world.body(), k, utime);
    body.lockstep = true;
    record.addBody(analysis::toBodySample(body));
    const BodyMotion motion = accepted(toBodyMotion(body, why), why);
    const supervisor_command_t command = supervisorCommand(setup.profile, utime * 1e-6, k, utime, ++seq);
    record.addSupervisor(analysis::toSupervisorSample(command, k));

    LegCommands commands;
    for (LegId leg : kAllLegs) {
      const int i = index(leg);
      const leg_sensor_t sensor = toLegSensorMessage(world.leg(leg), leg, k, utime);
      record.addSensor(leg, analysis::toLegSensorSample(sensor));
      LegInputs in;
      in.sensors = accepted(toLegSensors(sensor, leg, why), why);
      in.body = motion;
      in.supervisor = accepted(toSupervisorReference(previous_command, why), why);
      std::optional<CoordinationSignal>* slots[3] = {&in.neighbours.rostral, &in.neighbours.caudal,
                                                     &in.neighbours.contralateral};
      const std::optional<LegId> senders[3] = {rostral(leg), caudal(leg), contralateral(leg)};
      for (int slot = 0; slot < 3; ++slot)
        if (senders[slot] && previous_coordination[index(*senders[slot])])
          *slots[slot] = accepted(toCoordinationSignal(*previous_coordination[index(*senders[slot])], *senders[slot], why), why);
      if (!legs[std::size_t(i)].calibrated())
        for (LegId other : kAllLegs)
          if (other != leg && previous_coordination[index(other)] && previous_coordination[index(other)]->ground_contact)
            in.other_feet_on_ground.push_back(
                accepted(toCoordinationSignal(*previous_coordination[index(other)], other, why), why).foot);
      in.dt = (previous_utime && utime > *previous_utime) ? (utime - *previous_utime) * 1e-6 : 0.01;

      const LegOutputs out = legs[std::size_t(i)].step(in);
      coordination[std::size_t(i)] = toCoordinationMessage(out.coordination, k, utime, ++heartbeat[std::size_t(i)]);
      const leg_command_t leg_command = toLegCommand(out, leg, k, utime);
      if (const auto sample = analysis::toLegCommandSample(leg_command)) record.addCommand(leg, *sample);
      commands[std::size_t(i)] = fromLegCommandMessage(leg_command);
    }
    // The world publishes its last tick and stops: the agents answer it, nobody steps it.
    if (world.time() >= setup.duration_s - 1e-9) break;
    world.step(commands);
    if (observe) observe(world);
    for (int i = 0; i < kLegCount; ++i) previous_coordination[std::size_t(i)] = coordination[std::size_t(i)];
    previous_command = command;
    previous_utime = utime;
  }
  return std::move(record).build();
}

}  // namespace walknet::robustness
