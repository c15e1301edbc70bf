#include "walknet/robustness/episode_result.hpp"

#include <algorithm>
#include <cmath>

#include "walknet/analysis/behaviour_metrics.hpp"
#include "walknet/analysis/run_summary.hpp"

namespace walknet::robustness {
namespace {

using analysis::GaitTimeline;
using analysis::RunRecord;
using Thresholds = ResultThresholds;

constexpr double kTwoPi = 6.283185307179586;

bool overlaps(double a_from, double a_to, double b_from, double b_to) { return a_from < b_to && b_from < a_to; }

// Distance of two phases on the circle of one cycle, in [0, 0.5].
double phaseDistance(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 1.0);
  return std::min(d, 1.0 - d);
}

bool fellBetween(const RunRecord& record, double from_s, double to_s) {
  for (const analysis::BodySample& b : record.body) {
    const double t = record.secondsSinceStart(b.utime);
    if (t >= from_s && t <= to_s && b.fallen) return true;
  }
  return false;
}

// The mean of the body's speed along its own axis: on compliant ground the body jitters as
// the feet drift, which adds to the length of its path but not to this.
std::optional<double> meanForwardSpeed(const RunRecord& record, double from_s, double to_s) {
  double sum = 0;
  int n = 0;
  for (const analysis::BodySample& b : record.body) {
    const double t = record.secondsSinceStart(b.utime);
    if (t < from_s || t > to_s) continue;
    sum += b.forward_speed;
    ++n;
  }
  if (n == 0) return std::nullopt;
  return sum / n;
}

// See EpisodeResult::steps_to_settle.
std::optional<int> stepsToSettle(const std::array<analysis::LegSteps, kLegCount>& steps) {
  int worst = 0;
  auto pair = [&](const analysis::LegPair& p) -> bool {
    const analysis::LegSteps& leg = steps[std::size_t(index(p.leg))];
    const std::vector<analysis::PhaseSample> samples = analysis::phaseSamples(leg, steps[std::size_t(index(p.reference))]);
    if (int(samples.size()) < Thresholds::kMinSettleSamples) return false;
    double c = 0, s = 0;
    for (std::size_t i = samples.size() / 2; i < samples.size(); ++i) {
      c += std::cos(kTwoPi * samples[i].phase);
      s += std::sin(kTwoPi * samples[i].phase);
    }
    double final_phase = std::atan2(s, c) / kTwoPi;
    if (final_phase < 0) final_phase += 1.0;
    std::size_t settled = samples.size() - 1;
    while (settled > 0 && phaseDistance(samples[settled - 1].phase, final_phase) <= Thresholds::kSettlePhaseTolerance)
      --settled;
    const double at = samples[settled].time_s;
    const int before = int(std::count_if(leg.lift_offs.begin(), leg.lift_offs.end(), [&](double t) { return t < at; }));
    worst = std::max(worst, before);
    return true;
  };
  for (const auto& p : analysis::kIpsilateralPairs)
    if (!pair(p)) return std::nullopt;
  for (const auto& p : analysis::kContralateralPairs)
    if (!pair(p)) return std::nullopt;
  return worst;
}

}  // namespace

EpisodeResult evaluateEpisode(const Episode& episode, const RunRecord& record) {
  EpisodeResult r;
  r.id = episode.id;
  r.start_kind = episode.start_kind;
  r.ground = episode.ground;
  const Disturbances& d = episode.disturbances;
  r.pulled = d.pull.has_value();
  r.blocked = d.block_stance.has_value();
  r.geometry_changed = d.changed_leg.has_value();
  const analysis::FallSummary falls = analysis::summariseFalls(record);
  r.fell = falls.fell;
  r.fall_count = falls.fall_count;
  r.first_fall_s = falls.first_fall_s;
  r.fallen_at_end = !record.body.empty() && record.body.back().fallen;
  const double end_s = record.body.empty() ? 0.0 : record.secondsSinceStart(record.body.back().utime);
  const GaitTimeline timeline = analysis::buildGaitTimeline(record);
  r.path_length_m = analysis::summariseMotion(record, {0.0, end_s}).path_length_m;

  bool first_walk = true;
  for (std::size_t i = 0; i < episode.profile.size(); ++i) {
    const Setpoint& s = episode.profile[i];
    const double to = std::min(i + 1 < episode.profile.size() ? episode.profile[i + 1].time : end_s, end_s);
    if (!s.walking_on) continue;
    if (first_walk) {
      first_walk = false;
      if (!fellBetween(record, s.time, to)) {
        const analysis::GaitSummary gait = analysis::summariseGait(record, timeline, {s.time, to});
        r.steps_to_settle = stepsToSettle(gait.steps);
      }
    }
    if (to - s.time < Thresholds::kSettleSeconds + Thresholds::kMinJudgedSeconds) continue;
    SegmentResult seg;
    seg.from_s = s.time;
    seg.to_s = to;
    seg.v_ref = s.v_ref;
    seg.yaw_rate_ref = s.yaw_rate_ref;
    const double judged_from = s.time + Thresholds::kSettleSeconds;
    seg.fell = fellBetween(record, s.time, to);
    seg.disturbed = (d.pull && overlaps(d.pull->window.from, d.pull->window.to, judged_from, to)) ||
                    (d.block_stance && overlaps(d.block_stance->window.from, d.block_stance->window.to, judged_from, to));
    seg.judged = !seg.fell && !seg.disturbed;
    seg.speed_mps = meanForwardSpeed(record, judged_from, to);
    const analysis::TurningSummary turning = analysis::summariseTurning(record, {judged_from, to});
    if (turning.heading_rate_deg_per_s) seg.yaw_rate_rad_s = *turning.heading_rate_deg_per_s * kTwoPi / 360.0;
    if (seg.speed_mps && s.v_ref > 0) seg.speed_error = (*seg.speed_mps - s.v_ref) / s.v_ref;
    if (seg.yaw_rate_rad_s)
      seg.yaw_rate_error = (*seg.yaw_rate_rad_s - s.yaw_rate_ref) / std::max(std::abs(s.yaw_rate_ref), Thresholds::kYawRateFloor);
    seg.gait_from_s = judged_from;
    if (episode.held_reference) {
      // From any start posture the gait is to settle within five steps of each leg.
      for (LegId leg : kAllLegs) {
        const analysis::LegSteps steps = analysis::findSteps(timeline, leg, s.time, to);
        seg.gait_from_s = steps.lift_offs.size() >= std::size_t(Thresholds::kHeldGaitAfterSteps)
                              ? std::max(seg.gait_from_s, steps.lift_offs[Thresholds::kHeldGaitAfterSteps - 1])
                              : to;
      }
    }
    const analysis::GaitSummary gait = analysis::summariseGait(record, timeline, {seg.gait_from_s, to});
    seg.gait_judged = seg.judged && (!episode.held_reference || gait.coordination.evidence.min_cycles_per_leg >=
                                                                     analysis::GaitThresholds::kMinCyclesPerLeg);
    seg.gait = gait.coordination.gait.gait;
    seg.fraction_ge4_stance = gait.support.fraction_time_ge4_stance;
    seg.mean_duty_factor = gait.coordination.evidence.mean_duty_factor;
    for (const analysis::PhaseEstimate& p : gait.coordination.evidence.contralateral) {
      if (!p.phase) continue;
      seg.contralateral_phase_min = std::min(seg.contralateral_phase_min.value_or(1.0), *p.phase);
      seg.contralateral_phase_max = std::max(seg.contralateral_phase_max.value_or(0.0), *p.phase);
    }
    seg.back_to_front_left = gait.coordination.back_to_front_left;
    seg.back_to_front_right = gait.coordination.back_to_front_right;
    for (std::size_t i = 0; i < seg.ipsilateral_phase.size(); ++i) {
      const analysis::PhaseEstimate& p = gait.coordination.evidence.ipsilateral[i];
      seg.ipsilateral_phase[i] = p.phase;
      if (p.samples > 0) seg.ipsilateral_consistency[i] = p.consistency;
    }
    r.segments.push_back(seg);
  }
  return r;
}

}  // namespace walknet::robustness
