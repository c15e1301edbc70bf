#include "walknet/analysis/behaviour_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "svg_writer.hpp"
#include "walknet/analysis/coordination_metrics.hpp"
#include "walknet/analysis/plots.hpp"
#include "walknet/kinematics/angles.hpp"

namespace walknet::analysis {
namespace {

// A world time (scenario seconds, = utime) on the run's time axis (0 at the first body tick).
double runSeconds(const RunRecord& record, double world_s) {
  return world_s - 1e-6 * double(record.body.front().utime);
}

double timeOf(const RunRecord& record, const BodySample& b) { return record.secondsSinceStart(b.utime); }

// Unwrapped yaw at every body tick, relative to the first [rad].
std::vector<double> unwrappedYaw(const RunRecord& record) {
  std::vector<double> yaw(record.body.size(), 0.0);
  for (std::size_t i = 1; i < record.body.size(); ++i)
    yaw[i] = yaw[i - 1] + wrapAngle(record.body[i].roll_pitch_yaw.z() - record.body[i - 1].roll_pitch_yaw.z());
  return yaw;
}

Eigen::Vector2d headingOf(const BodySample& b) {
  return {std::cos(b.roll_pitch_yaw.z()), std::sin(b.roll_pitch_yaw.z())};
}

// The first body tick at or after t [s of the run]; body.size() if none.
std::size_t firstTickAtOrAfter(const RunRecord& record, double t) {
  std::size_t i = 0;
  while (i < record.body.size() && timeOf(record, record.body[i]) < t - 1e-9) ++i;
  return i;
}

LegSteps liftOffsBetween(const LegSteps& steps, double from_s, double to_s) {
  LegSteps out;
  for (double t : steps.lift_offs)
    if (t >= from_s && t < to_s) out.lift_offs.push_back(t);
  return out;
}

std::vector<LegId> neighboursOf(LegId leg) {
  std::vector<LegId> out;
  if (const auto r = rostral(leg)) out.push_back(*r);
  if (const auto c = caudal(leg)) out.push_back(*c);
  out.push_back(contralateral(leg));
  return out;
}

}  // namespace

std::string toString(PerturbationKind kind) {
  switch (kind) {
    case PerturbationKind::BlockStance: return "block_stance";
    case PerturbationKind::ClampFoot: return "clamp_foot";
    case PerturbationKind::Pull: return "pull";
  }
  return "unknown";
}

double phaseDistance(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 1.0);
  return std::min(d, 1.0 - d);
}

TurningSummary summariseTurning(const RunRecord& record, const MetricWindow& window) {
  using T = TurningThresholds;
  TurningSummary s;
  const auto& body = record.body;
  const std::vector<double> yaw = unwrappedYaw(record);
  const std::vector<const SupervisorSample*> commands = commandsInForce(record);

  std::optional<std::size_t> first, last;
  double yaw_ref_sum = 0.0;
  int walking_ticks = 0;
  for (std::size_t i = 0; i < body.size(); ++i) {
    if (!window.contains(timeOf(record, body[i]))) continue;
    if (!first) first = i;
    if (last) s.path_length_m += (body[i].position.head<2>() - body[*last].position.head<2>()).norm();
    last = i;
    if (commands[i] && commands[i]->walking_on) {
      yaw_ref_sum += commands[i]->yaw_rate_ref;
      ++walking_ticks;
    }
  }
  if (walking_ticks > 0) s.yaw_rate_ref_rad_per_s = yaw_ref_sum / walking_ticks;
  if (first && last && *last > *first) {
    const double turn = yaw[*last] - yaw[*first];
    s.heading_change_deg = turn * kRadToDeg;
    const double duration = timeOf(record, body[*last]) - timeOf(record, body[*first]);
    s.heading_rate_deg_per_s = s.heading_change_deg / duration;
    if (s.path_length_m > 0.0) s.curvature_per_m = turn / s.path_length_m;
    // On a circular arc the path length is radius * turned angle (R = s / theta).
    if (std::abs(s.heading_change_deg) >= T::kMinHeadingChangeForRadiusDeg && s.curvature_per_m)
      s.radius_m = 1.0 / std::abs(*s.curvature_per_m);
    if (std::abs(*s.heading_rate_deg_per_s) >= T::kStraightMaxHeadingRateDegPerS)
      s.direction = *s.heading_rate_deg_per_s > 0.0 ? "left" : "right";
    const Eigen::Vector2d h = headingOf(body[*first]);
    const Eigen::Vector2d d = body[*last].position.head<2>() - body[*first].position.head<2>();
    s.lateral_drift_m = h.x() * d.y() - h.y() * d.x();  // the component left of the heading
  }
  for (std::size_t i = 0; i < body.size(); ++i) {
    const double t = timeOf(record, body[i]);
    if (t + 1e-9 >= double(s.heading_per_second_deg.size())) s.heading_per_second_deg.push_back(yaw[i] * kRadToDeg);
  }
  return s;
}

HeightSummary summariseHeight(const RunRecord& record, const MetricWindow& window) {
  HeightSummary s;
  double sum = 0.0;
  int n = 0;
  for (const BodySample& b : record.body) {
    if (!window.contains(timeOf(record, b))) continue;
    s.min_m = s.min_m ? std::min(*s.min_m, b.height) : b.height;
    s.max_m = s.max_m ? std::max(*s.max_m, b.height) : b.height;
    if (!b.fallen) s.min_upright_m = s.min_upright_m ? std::min(*s.min_upright_m, b.height) : b.height;
    sum += b.height;
    ++n;
  }
  if (n > 0) s.mean_m = sum / n;
  return s;
}

RecoverySummary summariseRecovery(const RunRecord& record, const std::array<LegSteps, kLegCount>& steps,
                                  const Perturbation& perturbation) {
  using T = RecoveryThresholds;
  RecoverySummary s;
  s.perturbation = perturbation;
  const LegId leg = perturbation.leg;
  const double from = runSeconds(record, perturbation.from_s);
  const double to = runSeconds(record, perturbation.to_s);
  const LegSteps& own = steps[index(leg)];

  // The coordination before the perturbation: the leg's phase against each neighbour.
  const LegSteps before = liftOffsBetween(own, -std::numeric_limits<double>::infinity(), from);
  const std::vector<LegId> references = neighboursOf(leg);
  bool reference_known = true;
  for (LegId ref : references) {
    const PhaseEstimate p = relativePhase(leg, before, ref, steps[index(ref)]);
    s.pairs.push_back({ref, p.phase, p.consistency, p.samples});
    if (!p.phase || p.samples < T::kMinReferenceSamples) reference_known = false;
  }
  if (!reference_known) {
    s.note = "too few steps of " + std::string(name(leg)) + " before the perturbation (need " +
             std::to_string(T::kMinReferenceSamples) + " per pair in the gait window; start it later or use a smaller --skip)";
  }

  // Every step after it, judged against that reference.
  for (double t : own.lift_offs) {
    if (t < to) continue;
    StepAfterPerturbation step;
    step.lift_off_s = t;
    LegSteps one;
    one.lift_offs = {t};
    step.normal = reference_known;
    for (std::size_t r = 0; r < references.size(); ++r) {
      const PhaseEstimate p = relativePhase(leg, one, references[r], steps[index(references[r])]);
      step.phases.push_back(p.phase);
      if (!p.phase || !s.pairs[r].phase_before || phaseDistance(*p.phase, *s.pairs[r].phase_before) > T::kPhaseTolerance)
        step.normal = false;
    }
    s.steps_after.push_back(step);
  }
  if (!reference_known) return s;
  for (std::size_t k = 0; k + T::kConfirmSteps <= s.steps_after.size(); ++k) {
    const bool stays = std::all_of(s.steps_after.begin() + long(k), s.steps_after.begin() + long(k) + T::kConfirmSteps,
                                   [](const StepAfterPerturbation& x) { return x.normal; });
    if (!stays) continue;
    s.steps_to_recover = int(k) + 1;
    s.recovery_time_s = s.steps_after[k].lift_off_s - to;
    return s;
  }
  s.note = std::to_string(s.steps_after.size()) + " steps of " + std::string(name(leg)) +
           " after the perturbation, never " + std::to_string(T::kConfirmSteps) +
           " normal ones in a row: coordination did not come back within the run";
  return s;
}

PullSummary summarisePull(const RunRecord& record, const Perturbation& pull) {
  PullSummary s;
  s.perturbation = pull;
  const auto& body = record.body;
  const double from = runSeconds(record, pull.from_s);
  const double to = runSeconds(record, pull.to_s);
  const std::size_t start = firstTickAtOrAfter(record, from);
  const std::size_t end = firstTickAtOrAfter(record, to);
  if (start >= body.size()) return s;
  for (std::size_t i = start + 1; i <= end && i < body.size(); ++i)
    s.min_forward_speed_during_mps = s.min_forward_speed_during_mps
                                         ? std::min(*s.min_forward_speed_during_mps, body[i].forward_speed)
                                         : body[i].forward_speed;
  const std::size_t last_during = std::min(end, body.size() - 1);
  s.displacement_during_m =
      headingOf(body[start]).dot(body[last_during].position.head<2>() - body[start].position.head<2>());
  if (end >= body.size()) return s;
  const Eigen::Vector2d heading = headingOf(body[end]);
  // A tick's forward speed is that of the step that led to it, so the speeds after the
  // pull start one tick after its end.
  for (std::size_t i = end + 1; i < body.size() && timeOf(record, body[i]) <= to + kAfterPullSeconds; ++i) {
    s.min_forward_speed_after_mps =
        s.min_forward_speed_after_mps ? std::min(*s.min_forward_speed_after_mps, body[i].forward_speed)
                                      : body[i].forward_speed;
    const double along = heading.dot(body[i].position.head<2>() - body[end].position.head<2>());
    s.backward_after_m = std::max(s.backward_after_m, -along);
  }
  return s;
}

StartSummary summariseStart(const RunRecord& record, const GaitTimeline& timeline) {
  StartSummary s;
  const auto& body = record.body;
  const std::vector<const SupervisorSample*> commands = commandsInForce(record);
  std::size_t on = 0;
  while (on < body.size() && !(commands[on] && commands[on]->walking_on)) ++on;
  s.displacement_before_m = (body[std::min(on, body.size() - 1)].position.head<2>() - body.front().position.head<2>()).norm();
  if (on >= body.size()) return s;
  const double t_on = timeOf(record, body[on]);
  s.walking_on_s = t_on;
  s.started_from_standing = on > 0;
  const Eigen::Vector2d heading = headingOf(body[on]);
  for (std::size_t i = on; i < body.size(); ++i) {
    if (heading.dot(body[i].position.head<2>() - body[on].position.head<2>()) >= kStartDistanceM) {
      s.time_to_walk_s = timeOf(record, body[i]) - t_on;
      break;
    }
  }
  for (LegId leg : kAllLegs) {
    const LegSteps legSteps = findSteps(timeline, leg, t_on, timeline.time_s.empty() ? t_on : timeline.time_s.back());
    if (legSteps.lift_offs.empty()) continue;
    const double dt = legSteps.lift_offs.front() - t_on;
    s.time_to_first_lift_off_s = s.time_to_first_lift_off_s ? std::min(*s.time_to_first_lift_off_s, dt) : dt;
  }
  return s;
}

StandUpSummary summariseStandUp(const RunRecord& record, const GaitTimeline& timeline) {
  StandUpSummary s;
  const auto& body = record.body;
  std::optional<std::size_t> stand_up;
  for (std::size_t i = 1; i < body.size(); ++i)
    if (body[i - 1].fallen && !body[i].fallen) stand_up = i;
  s.fallen_at_end = body.back().fallen;
  if (!stand_up) return s;
  const double t = timeOf(record, body[*stand_up]);
  s.last_stand_up_s = t;
  s.distance_after_stand_up_m = (body.back().position.head<2>() - body[*stand_up].position.head<2>()).norm();
  for (LegId leg : kAllLegs) s.steps_after_stand_up += int(findSteps(timeline, leg, t, timeline.time_s.back()).touch_downs.size());
  return s;
}

FootHeightSummary summariseFootHeights(const RunRecord& record, const RobotGeometry& robot) {
  FootHeightSummary s;
  // Every sample (no thinning): the highest point matters, not the picture.
  const auto highest = [&](FootPhase phase, std::array<std::optional<double>, kLegCount>& by_leg,
                           std::optional<double>& overall) {
    const auto feet = footPoints(record, robot, phase, 0.0);
    for (LegId leg : kAllLegs) {
      auto& m = by_leg[index(leg)];
      for (const FootPoint& p : feet[index(leg)]) m = m ? std::max(*m, p.world.z()) : p.world.z();
      if (m) overall = overall ? std::max(*overall, *m) : *m;
    }
  };
  highest(FootPhase::Stance, s.max_stance_height_m, s.max_m);
  highest(FootPhase::Swing, s.max_swing_height_m, s.max_swing_m);
  return s;
}

std::string bodyHeightSvg(const RunRecord& record, const std::vector<Perturbation>& perturbations,
                          const HeightPlotOptions& options) {
  const double left = 60.0, right = 20.0, top = 30.0, bottom = 40.0;
  const double plot_w = options.width_px - left - right, plot_h = options.height_px - top - bottom;
  SvgWriter svg(options.width_px, options.height_px);
  const auto& body = record.body;
  const double t_end = body.empty() ? 1.0 : std::max(timeOf(record, body.back()), 1e-3);
  double h_max = 0.0;
  for (const BodySample& b : body) h_max = std::max(h_max, b.height);
  const TimePlot plot{left, top, plot_w, plot_h, t_end, std::max(0.05, h_max * 1.15)};

  for (const Perturbation& p : perturbations) {
    const double a = std::clamp(runSeconds(record, p.from_s), 0.0, t_end);
    const double b = std::clamp(runSeconds(record, p.to_s), 0.0, t_end);
    svg.rect(plot.x(a), top, std::max(1.0, plot.x(b) - plot.x(a)), plot_h, "fill=\"#dddddd\"");
    svg.text(plot.x(a) + 2.0, top + 12.0,
             toString(p.kind) + (p.kind == PerturbationKind::Pull ? "" : " " + std::string(name(p.leg))),
             "font-size=\"10\" fill=\"#555555\"");
  }
  for (std::size_t i = 0; i < body.size(); ++i) {
    if (!body[i].fallen) continue;
    std::size_t j = i;
    while (j + 1 < body.size() && body[j + 1].fallen) ++j;
    const double a = timeOf(record, body[i]), b = timeOf(record, body[j]);
    svg.rect(plot.x(a), top, std::max(1.0, plot.x(b) - plot.x(a)), plot_h, "fill=\"#f4b0b0\"");
    i = j;
  }
  plot.grid(svg);
  std::vector<Eigen::Vector2d> trace;
  trace.reserve(body.size());
  for (const BodySample& b : body) trace.emplace_back(plot.x(timeOf(record, b)), plot.y(b.height));
  svg.path(trace, false, "fill=\"none\" stroke=\"black\" stroke-width=\"1.2\"");
  svg.rect(left, top, plot_w, plot_h, "fill=\"none\" stroke=\"black\"");
  svg.text(left, 18.0, "body height above the ground [m] (red: fallen, grey: perturbation)");
  svg.text(left + plot_w, top + plot_h + 32.0, "time [s]", "text-anchor=\"end\"");
  return svg.finish();
}

}  // namespace walknet::analysis
