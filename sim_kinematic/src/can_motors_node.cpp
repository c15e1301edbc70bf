#include "walknet/sim_kinematic/can_motors_node.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "walknet/kinematics/angles.hpp"
#include "walknet/message_bus/process_status.hpp"
#include "walknet/sim_kinematic/sim_messages.hpp"

namespace walknet {

CanMotorsNode::CanMotorsNode(MessageBus& bus, const Clock& clock, const World& world, WorldMotors& motors,
                             const Channels& channels, CanMotorsNodeOptions options)
    : bus_(bus), clock_(clock), world_(world), motors_(motors), channels_(channels), options_(std::move(options)) {
  start_x_ = world_.body().pose.translation.x();
  start_y_ = world_.body().pose.translation.y();
  started_ = last_status_ = clock_.now();
}

void CanMotorsNode::stepWorld(double dt) {
  motors_.step(dt);
  bus_.publish(channels_.simGroundTruth(), toBodyStateMessage(world_.body(), world_.tick(), options_.wall_utime()));
}

void CanMotorsNode::run(const std::function<bool()>& stop, const std::function<void(Duration)>& wait) {
  const Duration period = fromSeconds(1.0 / options_.rate_hz);
  started_ = last_status_ = clock_.now();
  TimePoint last_step = started_;
  TimePoint next_step = started_ + period;
  const double max_step = kMaxStepPeriods * seconds(period);
  while (!stop()) {
    // Frames step the world before they are answered: a real motor replies with its state
    // of the moment, and the world steps in phase with the bridge's cycles (docs/simulator.md,
    // "CAN mode"; docs/hardware.md, "Testing without hardware"). The clock steps the world
    // only while no frames come.
    auto stepOnFrames = [&](double dt, Duration clock_after) {
      const TimePoint t = clock_.now();
      stepWorld(dt);
      ++frame_steps_;
      last_step = t;
      next_step = t + clock_after;  // the clock steps only when the frames stop
    };
    if (options_.lockstep) {
      // One step per cycle of the bridge, counted in frames, not in time (the VM's
      // scheduling jitter is tens of milliseconds): right before a state request to a motor
      // that got a new command since the last step is answered. The request's other
      // frames and the commands (also those that repeat the last one, of a joint at rest)
      // do not step.
      motors_.serviceBuses({}, [&] {
        motors_.disarm();
        stepOnFrames(seconds(period), period);
      });
    } else {
      // Real time: on frames that come at least 3/4 of a period after the last step, by the
      // time since it.
      motors_.serviceBuses([&] {
        if (clock_.now() - last_step < period * 3 / 4) return;
        stepOnFrames(std::min(seconds(clock_.now() - last_step), max_step), period + period / 2);
      });
    }
    const TimePoint now = clock_.now();
    if (options_.duration > 0 && now - started_ >= fromSeconds(options_.duration)) break;
    if (now >= next_step && options_.lockstep && motors_.motorsInMotorMode() > 0) {
      // A lockstep world waits for the bridge's next request, however long it takes (a
      // stalled VM must not step it on the clock); the clock steps only a robot out of
      // motor mode (before the activation, after the e-stop).
      next_step = now + period;
    } else if (now >= next_step) {
      stepWorld(options_.lockstep ? seconds(period) : std::min(seconds(now - last_step), max_step));
      last_step = now;
      next_step += period;
      if (now >= next_step) {  // a whole period late: do not run a burst of steps to catch up
        ++overruns_;
        next_step = now + period;
      }
      maybeReportStatus();
      continue;
    }
    maybeReportStatus();
    wait(next_step - now);  // returns early when a frame arrives
  }
  maybeReportStatus(true);
  if (options_.print_status) std::fprintf(stderr, "%s\n", summaryLine().c_str());
}

std::string CanMotorsNode::statusLine() const {
  const BodyOutput& b = world_.body();
  const WorldMotorsCounters& c = motors_.counters();
  char line[256];
  std::snprintf(line, sizeof line,
                "t=%.2f s  body x=%.3f y=%.3f m yaw=%.1f deg  stance=%d  %.0f steps/s  motors in motor mode %d/%d  "
                "rx %llu tx %llu%s",
                world_.time(), b.pose.translation.x(), b.pose.translation.y(), b.roll_pitch_yaw.z() * kRadToDeg,
                b.legs_in_stance, step_rate_, motors_.motorsInMotorMode(), kJointCount,
                static_cast<unsigned long long>(c.frames_received), static_cast<unsigned long long>(c.replies_sent),
                b.fallen ? "  FALLEN" : "");
  return line;
}

std::string CanMotorsNode::summaryLine() const {
  const BodyOutput& b = world_.body();
  const WorldMotorsCounters& c = motors_.counters();
  const double wall = seconds(clock_.now() - started_);
  std::ostringstream s;
  s.precision(4);
  s << options_.process_name << " (CAN) done: " << c.steps << " steps, " << world_.time() << " s simulated in " << wall
    << " s; body at x=" << b.pose.translation.x() << " y=" << b.pose.translation.y() << " m, moved "
    << std::hypot(b.pose.translation.x() - start_x_, b.pose.translation.y() - start_y_) << " m; falls "
    << world_.counters().falls << ", touch-downs " << world_.counters().touch_downs << "; frames " << c.frames_received
    << " (commands " << c.commands << ", ignored " << c.ignored_commands << ", special " << c.special_frames
    << "), replies " << c.replies_sent << " (" << c.send_failures << " failed), unknown " << c.unknown_frames
    << ", steps on frames " << frame_steps_ << ", late steps " << overruns_;
  return s.str();
}

void CanMotorsNode::maybeReportStatus(bool force) {
  const TimePoint now = clock_.now();
  const double elapsed = seconds(now - last_status_);
  if (!force && elapsed < options_.status_period) return;
  const std::uint64_t steps = motors_.counters().steps;
  if (elapsed > 0) step_rate_ = static_cast<double>(steps - steps_at_last_status_) / elapsed;
  steps_at_last_status_ = steps;
  last_status_ = now;
  ProcessStatus status;
  status.state = world_.body().fallen ? StatusState::Degraded : StatusState::Running;
  status.tick = world_.tick();
  status.rate_hz = step_rate_;
  status.messages_received = static_cast<int64_t>(motors_.counters().frames_received);
  status.messages_dropped = static_cast<int64_t>(motors_.counters().unknown_frames);
  status.detail = statusLine();
  publishProcessStatus(bus_, channels_, options_.process_name, status, options_.wall_utime());
  if (options_.print_status && !force) std::fprintf(stderr, "%s\n", status.detail.c_str());
}

}  // namespace walknet
