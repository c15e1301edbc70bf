#pragma once
// Synthetic runs for the analyser's tests: each leg steps with a given period, duty factor
// and phase offset, the body walks along a known path. Nothing here comes from the
// analyser, so the tests compare its output against numbers chosen independently.

#include <array>
#include <cmath>
#include <functional>
#include <random>

#include "walknet/analysis/run_record.hpp"

namespace walknet::analysis::testing {

inline constexpr double kTickSeconds = 0.01;

struct LegPattern {
  double period_s = 1.0;
  double duty = 0.5;
  double offset = 0.0;  // lift-off at t = offset * period (mod period) [cycles]
};

// Swing while the phase of the cycle, counted from lift-off, is below 1 - duty.
inline bool inStance(const LegPattern& p, double t) {
  double phase = std::fmod(t / p.period_s - p.offset, 1.0);
  if (phase < 0) phase += 1.0;
  return phase >= (1.0 - p.duty) - 1e-9;
}

struct SyntheticRun {
  double duration_s = 12.0;
  double speed_mps = 0.1;  // straight along +x
  std::array<LegPattern, kLegCount> legs{};
  // Optional overrides.
  std::function<Eigen::Vector3d(double)> position;  // body position at t
  std::function<double(double)> yaw;                 // yaw at t
  std::function<bool(double)> fallen;
  std::function<bool(LegId, double)> stance;  // replaces the patterns
  double v_ref = 0.1;
};

inline RunRecord makeRecord(const SyntheticRun& run, bool with_sensors = true) {
  RunRecordBuilder b;
  const int ticks = int(std::lround(run.duration_s / kTickSeconds)) + 1;
  b.addSupervisor({0, true, run.v_ref, 0.0});
  for (int k = 0; k < ticks; ++k) {
    const double t = k * kTickSeconds;
    BodySample body;
    body.tick = 1000 + k;  // ticks need not start at 0
    body.utime = 5'000'000 + std::int64_t(k) * 10'000;
    body.position = run.position ? run.position(t) : Eigen::Vector3d(run.speed_mps * t, 0.0, 0.2);
    body.roll_pitch_yaw = Eigen::Vector3d(0.0, 0.0, run.yaw ? run.yaw(t) : 0.0);
    body.fallen = run.fallen ? run.fallen(t) : false;
    int down = 0;
    for (LegId leg : kAllLegs) {
      const bool st = run.stance ? run.stance(leg, t) : inStance(run.legs[index(leg)], t);
      down += st;
      if (with_sensors) {
        LegSensorSample s;
        s.tick = body.tick;
        s.utime = body.utime;
        s.angles = JointAngles(0.0, -0.3, 0.2);
        s.ground_contact = st;
        b.addSensor(leg, s);
      } else {
        b.addCommand(leg, {body.tick, st ? ControllerState::Stance : ControllerState::Swing});
      }
    }
    body.legs_in_stance = down;
    body.supported = down >= 3;
    body.stability_margin = 0.05 + 0.01 * down;
    b.addBody(body);
  }
  return std::move(b).build();
}

// Tripod: L1 R2 L3 together, L2 R1 R3 half a cycle later.
inline SyntheticRun tripodRun() {
  SyntheticRun run;
  for (LegId leg : kAllLegs) {
    const bool group_a = leg == LegId::L1 || leg == LegId::R2 || leg == LegId::L3;
    run.legs[index(leg)] = {1.0, 0.5, group_a ? 0.0 : 0.5};
  }
  return run;
}

// Tetrapod, back-to-front wave: on each side hind, middle, front lift a third of a cycle
// apart; the right side half a cycle behind the left; duty 2/3, so four legs are always down.
inline SyntheticRun tetrapodRun() {
  SyntheticRun run;
  run.speed_mps = 0.05;
  run.duration_s = 20.0;
  const double period = 1.5;
  for (LegId leg : kAllLegs) {
    const double wave = (2 - segment(leg)) / 3.0;  // hind 0, middle 1/3, front 2/3
    const double side_offset = side(leg) == Side::Right ? 0.5 : 0.0;
    run.legs[index(leg)] = {period, 2.0 / 3.0, std::fmod(wave + side_offset, 1.0)};
  }
  return run;
}

}  // namespace walknet::analysis::testing
