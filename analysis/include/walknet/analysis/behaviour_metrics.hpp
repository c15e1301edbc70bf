#pragma once
// The metrics the behaviour scenarios of Cruse et al. 1998 are judged by (docs/behaviour.md,
// docs/analysis.md "Behaviour metrics"): turning (radius from the body path, heading per
// second), body height, recovery of coordination after a leg was stopped, what a pull did,
// how long the start from standing took, getting up after a fall, and how high the stance
// feet stood (on top of an obstacle).

#include <Eigen/Core>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "walknet/analysis/gait_timeline.hpp"
#include "walknet/analysis/run_record.hpp"
#include "walknet/kinematics/geometry.hpp"

namespace walknet::analysis {

// A disturbance the world applied (from the scenario file the run used: block_stance,
// clamp_foot, pull; docs/simulator.md). Times are the world's simulated seconds (utime).
enum class PerturbationKind { BlockStance, ClampFoot, Pull };
std::string toString(PerturbationKind kind);

struct Perturbation {
  PerturbationKind kind = PerturbationKind::BlockStance;
  LegId leg = LegId::L1;  // the leg held (BlockStance, ClampFoot); unused for Pull
  double from_s = 0.0;
  double to_s = 0.0;
  Eigen::Vector3d pull_velocity = Eigen::Vector3d::Zero();  // world frame [m/s], Pull only
};

// The window of the metrics that use one, in the run's seconds (since the first body tick).
struct MetricWindow {
  double start_s = 0.0;
  double end_s = 0.0;
  bool contains(double t) const { return t >= start_s && t <= end_s; }
};

// --- turning ---------------------------------------------------------------------------
struct TurningThresholds {
  // Below this heading change over the window the path has no meaningful radius.
  static constexpr double kMinHeadingChangeForRadiusDeg = 10.0;
  // Below this mean heading rate the walk counts as straight.
  static constexpr double kStraightMaxHeadingRateDegPerS = 1.0;
};

struct TurningSummary {
  double heading_change_deg = 0.0;     // over the window, unwrapped, + = left
  std::optional<double> heading_rate_deg_per_s;  // heading change / window duration
  std::optional<double> yaw_rate_ref_rad_per_s;  // mean reference over the window's walking ticks
  double path_length_m = 0.0;          // xy path inside the window
  std::optional<double> curvature_per_m;  // heading change [rad] / path length, + = left
  std::optional<double> radius_m;      // 1 / |curvature| when the heading changed enough
  std::string direction = "straight";  // "left", "right" or "straight"
  // Displacement across the initial heading over the window, + = left (drift of a
  // straight walk) [m].
  double lateral_drift_m = 0.0;
  // Unwrapped heading relative to the first tick, at 0 s, 1 s, 2 s, ... of the run [deg].
  std::vector<double> heading_per_second_deg;
};

TurningSummary summariseTurning(const RunRecord& record, const MetricWindow& window);

// --- body height -------------------------------------------------------------------------
struct HeightSummary {
  std::optional<double> min_m, mean_m, max_m;  // body_state.height over the window
  std::optional<double> min_upright_m;         // the same over ticks not fallen
};

HeightSummary summariseHeight(const RunRecord& record, const MetricWindow& window);

// --- recovery after a leg was stopped ------------------------------------------------------
struct RecoveryThresholds {
  // A step is normal when the perturbed leg's phase relative to every neighbour is within
  // this many cycles (on the circle) of the mean phase before the perturbation.
  static constexpr double kPhaseTolerance = 0.12;
  // ... and coordination is back when this many consecutive steps are normal.
  static constexpr int kConfirmSteps = 2;
  // The reference needs this many phase samples per pair before the perturbation.
  static constexpr int kMinReferenceSamples = 2;
};

struct PairPhaseChange {
  LegId reference = LegId::L1;
  std::optional<double> phase_before;  // circular mean before the perturbation
  double consistency_before = 0.0;
  int samples_before = 0;
};

struct StepAfterPerturbation {
  double lift_off_s = 0.0;
  std::vector<std::optional<double>> phases;  // relative to each pair's reference, in pair order
  bool normal = false;
};

struct RecoverySummary {
  Perturbation perturbation;
  std::vector<PairPhaseChange> pairs;  // the leg against its ipsilateral and contralateral neighbours
  std::vector<StepAfterPerturbation> steps_after;  // the leg's lift-offs after the perturbation ended
  // 1 = the first step after the perturbation is already normal (and stays so for
  // kConfirmSteps steps); empty when coordination did not come back within the run.
  std::optional<int> steps_to_recover;
  std::optional<double> recovery_time_s;  // from the end of the perturbation to that lift-off
  std::string note;                       // why there is no number, if there is none
};

RecoverySummary summariseRecovery(const RunRecord& record, const std::array<LegSteps, kLegCount>& steps,
                                  const Perturbation& perturbation);

// --- a pull on the body ------------------------------------------------------------------
inline constexpr double kAfterPullSeconds = 2.0;  // how long after a pull is watched

struct PullSummary {
  Perturbation perturbation;
  std::optional<double> min_forward_speed_during_mps;
  std::optional<double> min_forward_speed_after_mps;  // over [to, to + kAfterPullSeconds]
  double displacement_during_m = 0.0;  // along the heading at the start of the pull, + = forward
  // The largest displacement backwards (along the heading at the end of the pull) from
  // where the pull left the body, over [to, to + kAfterPullSeconds]; 0 if it never went back.
  double backward_after_m = 0.0;
};

PullSummary summarisePull(const RunRecord& record, const Perturbation& pull);

// --- starting from standing ------------------------------------------------------------------
inline constexpr double kStartDistanceM = 0.02;  // moved this far forward = walking

struct StartSummary {
  std::optional<double> walking_on_s;          // first tick with walking_on in force
  bool started_from_standing = false;          // walking_on was off (or absent) before it
  double displacement_before_m = 0.0;          // xy displacement before walking_on (whole run if never)
  std::optional<double> time_to_walk_s;        // walking_on -> body kStartDistanceM further along its heading
  std::optional<double> time_to_first_lift_off_s;  // walking_on -> first lift-off of any leg
};

StartSummary summariseStart(const RunRecord& record, const GaitTimeline& timeline);

// --- getting up after falls ----------------------------------------------------------------
struct StandUpSummary {
  std::optional<double> last_stand_up_s;   // last transition fallen -> standing
  bool fallen_at_end = false;
  std::optional<double> distance_after_stand_up_m;  // xy, from the last stand-up to the end
  int steps_after_stand_up = 0;            // touch-downs of all legs after the last stand-up
};

StandUpSummary summariseStandUp(const RunRecord& record, const GaitTimeline& timeline);

// --- stance feet ---------------------------------------------------------------------------
struct FootHeightSummary {
  std::array<std::optional<double>, kLegCount> max_stance_height_m{};  // world z while in stance
  std::optional<double> max_m;                                         // over all legs
  // World z of the foot while off the ground: how high a swing lifted it (over an obstacle).
  std::array<std::optional<double>, kLegCount> max_swing_height_m{};
  std::optional<double> max_swing_m;
};

FootHeightSummary summariseFootHeights(const RunRecord& record, const RobotGeometry& robot);

// --- the picture of the body height ---------------------------------------------------------
struct HeightPlotOptions {
  double width_px = 1000.0;
  double height_px = 260.0;
};
// Body height against time, the fallen intervals shaded red and each perturbation grey.
std::string bodyHeightSvg(const RunRecord& record, const std::vector<Perturbation>& perturbations,
                          const HeightPlotOptions& options);

// Circular distance of two phases in cycles, in [0, 0.5].
double phaseDistance(double a, double b);

}  // namespace walknet::analysis
