#pragma once
// The CAN-mode world process (sim_kinematic, sim_mujoco --io can) without its main()
// (docs/simulator.md, "CAN mode"):
// answers the motors' CAN frames as they arrive, steps the world when frames come at least
// 3/4 of a period after the last step (and at a fixed rate of the injected clock while none
// come), and publishes on the message bus only what is not the robot's: the true
// body state on SIM_GROUND_TRUTH (BODY_STATE and LEG_SENSOR_<leg> come from hw_bridge)
// and its status. It neither reads leg commands nor the emergency stop: the motors obey
// the frames on the wire, as real ones do.

#include <functional>
#include <string>

#include "walknet/clock.hpp"
#include "walknet/message_bus/message_bus.hpp"
#include "walknet/message_bus/topics.hpp"
#include "walknet/sim_kinematic/can_motors.hpp"

namespace walknet {

struct CanMotorsNodeOptions {
  double rate_hz = 100.0;        // world steps per second of the clock
  double duration = 0.0;         // seconds of the clock to run; 0 = until stopped
  double status_period = 1.0;    // status message and stderr line [s]
  bool print_status = true;      // the once-a-second line on stderr
  // Lockstep with the bridge (hw_bridge --lockstep): the world steps exactly one period on
  // each state request (frames repeating their motors' last ones: the bridge's sample)
  // to a motor that got a new command since the last step, however long the bridge took;
  // on the clock only while no motor is in motor mode (before the activation, after the
  // e-stop): a stalled VM must not step it.
  bool lockstep = false;
  std::function<std::int64_t()> wall_utime = wallClockUtime;  // stamps SIM_GROUND_TRUTH and status
  std::string process_name = "sim_kinematic";  // of STATUS_<name> and the summary
};

class CanMotorsNode {
 public:
  std::uint64_t frameSteps() const { return frame_steps_; }
  // A late step integrates the clock time since the previous step, up to this many
  // periods: real motors keep moving while a process is descheduled, but a long stall
  // must not turn into one huge step.
  static constexpr double kMaxStepPeriods = 3.0;

  // `world` is what `motors` drive (its body and counters are reported).
  CanMotorsNode(MessageBus& bus, const Clock& clock, const World& world, WorldMotors& motors,
                const Channels& channels, CanMotorsNodeOptions options);

  // Until `stop()` or the duration: answer frames, step on time. `wait(timeout)` blocks
  // until a CAN frame may be readable or `timeout` passed (poll on the sockets in main,
  // a fake clock's advance in tests).
  void run(const std::function<bool()>& stop, const std::function<void(Duration)>& wait);
  // One step now: the world, then its true body state on SIM_GROUND_TRUTH.
  void stepWorld(double dt);

  std::string statusLine() const;
  std::string summaryLine() const;
  std::uint64_t overruns() const { return overruns_; }

 private:
  void maybeReportStatus(bool force = false);

  MessageBus& bus_;
  const Clock& clock_;
  const World& world_;
  WorldMotors& motors_;
  Channels channels_;
  CanMotorsNodeOptions options_;
  TimePoint started_{};
  TimePoint last_status_{};
  std::uint64_t steps_at_last_status_ = 0;
  double step_rate_ = 0.0;
  double start_x_ = 0.0, start_y_ = 0.0;
  std::uint64_t overruns_ = 0;
  std::uint64_t frame_steps_ = 0;  // steps taken when frames came (the rest on the clock)
};

}  // namespace walknet
