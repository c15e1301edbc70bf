#pragma once
// The numbers that say how a run went, computed from a RunRecord, and their JSON form
// (summary.json). Each group of metrics has its own struct and function so that later
// metrics (recovery after a perturbation, turning radius, height trace, step tables
// against speed) are one more struct and one more call in summarise().

#include <nlohmann/json.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "walknet/analysis/behaviour_metrics.hpp"
#include "walknet/analysis/coordination_metrics.hpp"
#include "walknet/analysis/gait_timeline.hpp"
#include "walknet/analysis/run_record.hpp"

namespace walknet::analysis {

struct AnalysisOptions {
  double skip_s = 2.0;  // the first seconds (start-up) are left out of the gait metrics
  // The disturbances of the run's scenario: each leg perturbation gets a recovery
  // summary, each pull a pull summary.
  std::vector<Perturbation> perturbations;
  // The robot's geometry, for the stance-foot heights (none without it).
  std::optional<RobotGeometry> robot;
  // Where the gait's stance comes from (buildGaitTimeline).
  StanceSource stance_source = StanceSource::GroundContact;
};

// The part of the run the gait metrics look at: from skip_s after the first tick to the last.
struct TimeWindow {
  double start_s = 0.0;
  double end_s = 0.0;
  double duration() const { return end_s - start_s; }
  bool contains(double t) const { return t >= start_s && t <= end_s; }
};

// Where the body went (whole run, except the speeds, which use the window).
struct MotionSummary {
  double distance_m = 0.0;          // net xy displacement, first to last tick
  double path_length_m = 0.0;       // summed xy path, first to last tick
  // xy path inside the window, between body positions kSpeedSampleSeconds apart (the
  // first and last tick of the window included) / window duration
  std::optional<double> mean_speed_mps;
  static constexpr double kSpeedSampleSeconds = 0.5;
  std::optional<double> v_ref_mps;        // mean v_ref over the window's ticks with walking_on
  double heading_change_deg = 0.0;  // final yaw - initial yaw, unwrapped
  double walking_on_fraction = 0.0; // of the window's ticks
};

struct FallSummary {
  bool fell = false;
  int fall_count = 0;                 // transitions into "fallen" (a run starting fallen counts 1)
  std::optional<double> first_fall_s;
};

// Support inside the window.
struct SupportSummary {
  std::optional<int> min_legs_in_stance;
  double mean_legs_in_stance = 0.0;
  double fraction_time_ge4_stance = 0.0;
  double fraction_time_ge5_stance = 0.0;
  std::optional<double> min_stability_margin_m;  // finite margins while not fallen
  int unsupported_ticks = 0;                     // not fallen, but not supported either
};

struct LegSummary {
  LegId leg = LegId::L1;
  StanceSource stance_source = StanceSource::None;
  int steps = 0;  // complete swing phases in the window
  int cycles = 0;
  std::optional<double> duty_factor;       // mean over complete cycles
  std::optional<double> step_period_s;     // mean
  std::optional<double> stance_duration_s; // mean
  std::optional<double> swing_duration_s;  // mean
};

struct CoordinationSummary {
  GaitEvidence evidence;  // holds the phases of kIpsilateralPairs and kContralateralPairs
  bool back_to_front_left = false;
  bool back_to_front_right = false;
  GaitDecision gait;
};

// Means over the legs that have complete cycles: the numbers a speed sweep tabulates.
struct LegMeans {
  std::optional<double> duty_factor, step_period_s, stance_duration_s, swing_duration_s;
};

struct RunSummary {
  AnalysisOptions options;
  std::size_t ticks = 0;
  std::int64_t missing_ticks = 0;  // gaps in the body's tick numbers (messages the logger lost)
  double duration_s = 0.0;
  std::optional<double> tick_period_s;  // median spacing of the body ticks
  TimeWindow window;
  MotionSummary motion;
  FallSummary falls;
  SupportSummary support;
  std::array<LegSummary, kLegCount> legs{};
  LegMeans leg_means;
  CoordinationSummary coordination;
  TurningSummary turning;
  HeightSummary body_height;
  std::vector<RecoverySummary> recoveries;  // one per leg perturbation of the options
  std::vector<PullSummary> pulls;           // one per pull of the options
  StartSummary start;
  StandUpSummary stand_up;
  std::optional<FootHeightSummary> feet;    // with options.robot
  int active_fault_count = 0;
  std::uint64_t duplicate_ticks = 0;
  std::uint64_t rejected_samples = 0;
  std::vector<std::string> warnings;  // e.g. "the window is empty: --skip is longer than the run"
};

// Throws std::invalid_argument if the record has no body samples or skip_s is negative.
RunSummary summarise(const RunRecord& record, const AnalysisOptions& options);

MotionSummary summariseMotion(const RunRecord& record, const TimeWindow& window);
FallSummary summariseFalls(const RunRecord& record);
SupportSummary summariseSupport(const RunRecord& record, const GaitTimeline& timeline, const TimeWindow& window);

// The stepping of the legs inside one window: each leg's steps, their means and the gait
// named from the phases. summarise() computes it over the run's window; the robustness
// benchmark over every held reference of a run.
struct GaitSummary {
  SupportSummary support;
  std::array<LegSteps, kLegCount> steps;
  std::array<LegSummary, kLegCount> legs{};
  LegMeans leg_means;
  CoordinationSummary coordination;
};
GaitSummary summariseGait(const RunRecord& record, const GaitTimeline& timeline, const TimeWindow& window);

// summary.json, fields in a fixed, readable order. Missing values (no steps, no supervisor commands) are null, never NaN.
nlohmann::ordered_json toJson(const RunSummary& summary);

// A few lines for the terminal: distance, speed against v_ref, gait, falls, per-leg steps.
std::string humanSummary(const RunSummary& summary);

}  // namespace walknet::analysis
