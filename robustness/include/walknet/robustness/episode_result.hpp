#pragma once
// What one episode of the robustness benchmark did, computed from its RunRecord with the
// analyser's metrics (docs/robustness.md, "Per episode").

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "walknet/analysis/coordination_metrics.hpp"
#include "walknet/analysis/run_record.hpp"
#include "walknet/robustness/episode.hpp"

namespace walknet::robustness {

// The thresholds of the per-segment judgements (docs/robustness.md).
struct ResultThresholds {
  static constexpr double kSettleSeconds = 2.0;    // after a reference changes, before it is judged
  static constexpr double kMinJudgedSeconds = 2.0; // a held reference shorter than settle + this is not judged
  static constexpr double kYawRateFloor = 0.1;     // yaw errors relative to max(|ref|, this) [rad/s]
  static constexpr double kSettlePhaseTolerance = 0.1;  // a settled phase stays this close to its final value
  static constexpr int kMinSettleSamples = 6;      // phase samples a pair needs for a settling judgement
  static constexpr int kHeldGaitAfterSteps = 5;    // held-reference episodes: the gait is judged after every leg's 5th lift-off
};

// One held reference with walking_on (a setpoint that lasts; the 0.25 s steps of a ramp
// are not held references), judged from kSettleSeconds after it began to its end.
struct SegmentResult {
  double from_s = 0.0, to_s = 0.0;  // the setpoint's time in force
  double v_ref = 0.0, yaw_rate_ref = 0.0;
  bool judged = false;     // long enough, no fall and no disturbance inside the judged part
  bool fell = false;       // a fall between from_s and to_s
  bool disturbed = false;  // a pull or a blocked stance overlaps the judged part
  std::optional<double> speed_mps;         // mean forward speed (along the body) over the judged part
  std::optional<double> yaw_rate_rad_s;    // heading change / time over the judged part
  std::optional<double> speed_error;       // (speed - v_ref) / v_ref
  std::optional<double> yaw_rate_error;    // (yaw rate - ref) / max(|ref|, kYawRateFloor)
  // The gait is judged over the judged part, or in a held-reference episode from every
  // leg's kHeldGaitAfterSteps-th lift-off on (gait_judged: the analyser's minimum of
  // complete cycles per leg fits in that).
  bool gait_judged = false;
  double gait_from_s = 0.0;
  std::string gait;                        // the analyser's name for the gait-judged part
  double fraction_ge4_stance = 0.0;
  std::optional<double> mean_duty_factor;
  std::optional<double> contralateral_phase_min, contralateral_phase_max;
  bool back_to_front_left = false, back_to_front_right = false;
  // The ipsilateral phases the waves are judged by (L1-L2, L2-L3, R1-R2, R2-R3: when the
  // rostral leg lifts off in its caudal neighbour's cycle) and their consistency.
  std::array<std::optional<double>, analysis::kIpsilateralPairs.size()> ipsilateral_phase{}, ipsilateral_consistency{};
};

struct EpisodeResult {
  std::string id;
  StartKind start_kind = StartKind::Uniform;
  GroundKind ground = GroundKind::Flat;
  bool pulled = false, blocked = false, geometry_changed = false;
  bool fell = false;
  int fall_count = 0;
  std::optional<double> first_fall_s;
  bool fallen_at_end = false;
  double path_length_m = 0.0;
  std::vector<SegmentResult> segments;
  // Of the first held reference from the start posture: the most lift-offs any leg made
  // before every phase to its neighbours stayed within kSettlePhaseTolerance of its final
  // value; empty when the segment was too short to tell, or a fall came first.
  std::optional<int> steps_to_settle;
  double wall_seconds = 0.0;         // to simulate it (set by the runner)
};

EpisodeResult evaluateEpisode(const Episode& episode, const analysis::RunRecord& record);

}  // namespace walknet::robustness
