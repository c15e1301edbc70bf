#pragma once
// Swing and stance of every leg on one time axis, and the step cycles found in it.
// Stance means "foot on the ground" (leg_sensor_t.ground_contact): that is what the gait
// diagrams of Cruse et al. 1998, Fig. 1, show. A leg without sensor messages falls back to
// its controller state (leg_command_t.state; "standing" counts as stance).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "walknet/analysis/run_record.hpp"

namespace walknet::analysis {

enum class Contact : std::int8_t { Unknown = -1, Swing = 0, Stance = 1 };

enum class StanceSource { GroundContact, ControllerState, None };
std::string toString(StanceSource source);

// The swing/stance state of each leg at every body tick (the leg's latest sample at or
// before that tick; Unknown before its first sample).
struct GaitTimeline {
  std::vector<std::int64_t> ticks;
  std::vector<double> time_s;  // since the first body tick [s]
  std::array<std::vector<Contact>, kLegCount> contact;
  std::array<StanceSource, kLegCount> source{};

  std::size_t size() const { return ticks.size(); }
  // Legs in stance at sample i, or -1 if any leg is Unknown there.
  int legsInStance(std::size_t i) const;
};

// Each leg's stance from its sensors' ground contact where the record has them (the
// feet's truth), else from its controller's state; with `prefer` ControllerState from the
// controller's state where the record has it (the coordination's intent: in the physical
// world a foot's contact also comes and goes within a swing or a stance).
GaitTimeline buildGaitTimeline(const RunRecord& record, StanceSource prefer = StanceSource::GroundContact);

// One complete step cycle: lift-off, touch-down, next lift-off [s].
struct StepCycle {
  double lift_off_s = 0.0;
  double touch_down_s = 0.0;
  double next_lift_off_s = 0.0;
  double period() const { return next_lift_off_s - lift_off_s; }
  double swingDuration() const { return touch_down_s - lift_off_s; }
  double stanceDuration() const { return next_lift_off_s - touch_down_s; }
  // Fraction of the cycle on the ground (the duty factor of the gait literature).
  double dutyFactor() const { return stanceDuration() / period(); }
};

// The swing/stance transitions of one leg inside a time window. A transition is timed at
// the first sample in the new state; Unknown samples are skipped (the state before and
// after them is compared).
struct LegSteps {
  std::vector<double> lift_offs;    // [s]
  std::vector<double> touch_downs;  // [s]
  int complete_swings = 0;          // lift-off followed by touch-down, both in the window
  std::vector<StepCycle> cycles;    // lift-off, touch-down, lift-off, all in the window
};

LegSteps findSteps(const GaitTimeline& timeline, LegId leg, double window_start_s, double window_end_s);

}  // namespace walknet::analysis
