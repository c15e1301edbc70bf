#include "walknet/analysis/run_summary.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "walknet/kinematics/angles.hpp"

namespace walknet::analysis {
namespace {

std::optional<double> meanOf(const std::vector<double>& values) {
  if (values.empty()) return std::nullopt;
  return std::accumulate(values.begin(), values.end(), 0.0) / double(values.size());
}

std::optional<double> medianSpacing(const std::vector<double>& times) {
  if (times.size() < 2) return std::nullopt;
  std::vector<double> d;
  d.reserve(times.size() - 1);
  for (std::size_t i = 1; i < times.size(); ++i) d.push_back(times[i] - times[i - 1]);
  std::nth_element(d.begin(), d.begin() + long(d.size() / 2), d.end());
  return d[d.size() / 2];
}

double xyDistance(const BodySample& a, const BodySample& b) {
  return (b.position.head<2>() - a.position.head<2>()).norm();
}

LegSummary summariseLeg(LegId leg, StanceSource source, const LegSteps& steps) {
  LegSummary s;
  s.leg = leg;
  s.stance_source = source;
  s.steps = steps.complete_swings;
  s.cycles = int(steps.cycles.size());
  std::vector<double> duty, period, stance, swing;
  for (const StepCycle& c : steps.cycles) {
    duty.push_back(c.dutyFactor());
    period.push_back(c.period());
    stance.push_back(c.stanceDuration());
    swing.push_back(c.swingDuration());
  }
  s.duty_factor = meanOf(duty);
  s.step_period_s = meanOf(period);
  s.stance_duration_s = meanOf(stance);
  s.swing_duration_s = meanOf(swing);
  return s;
}

CoordinationSummary summariseCoordination(const std::array<LegSteps, kLegCount>& steps,
                                          const std::array<LegSummary, kLegCount>& legs,
                                          const SupportSummary& support) {
  CoordinationSummary c;
  auto phaseOf = [&](const LegPair& p) {
    return relativePhase(p.leg, steps[index(p.leg)], p.reference, steps[index(p.reference)]);
  };
  auto& ipsi = c.evidence.ipsilateral;
  for (std::size_t i = 0; i < kIpsilateralPairs.size(); ++i) ipsi[i] = phaseOf(kIpsilateralPairs[i]);
  for (std::size_t i = 0; i < kContralateralPairs.size(); ++i)
    c.evidence.contralateral[i] = phaseOf(kContralateralPairs[i]);
  // kIpsilateralPairs: L1-L2, L2-L3 on the left, R1-R2, R2-R3 on the right.
  c.back_to_front_left = metachronalBackToFront(ipsi[0], ipsi[1]);
  c.back_to_front_right = metachronalBackToFront(ipsi[2], ipsi[3]);

  c.evidence.min_cycles_per_leg = std::numeric_limits<int>::max();
  std::vector<double> duties;
  for (const LegSummary& leg : legs) {
    c.evidence.min_cycles_per_leg = std::min(c.evidence.min_cycles_per_leg, leg.cycles);
    if (leg.duty_factor) duties.push_back(*leg.duty_factor);
  }
  c.evidence.mean_duty_factor = meanOf(duties);
  c.evidence.fraction_time_ge4_stance = support.fraction_time_ge4_stance;
  c.evidence.fraction_time_ge5_stance = support.fraction_time_ge5_stance;
  c.gait = classifyGait(c.evidence);
  return c;
}

LegMeans legMeans(const std::array<LegSummary, kLegCount>& legs) {
  std::vector<double> duty, period, stance, swing;
  for (const LegSummary& l : legs) {
    if (l.duty_factor) duty.push_back(*l.duty_factor);
    if (l.step_period_s) period.push_back(*l.step_period_s);
    if (l.stance_duration_s) stance.push_back(*l.stance_duration_s);
    if (l.swing_duration_s) swing.push_back(*l.swing_duration_s);
  }
  return {meanOf(duty), meanOf(period), meanOf(stance), meanOf(swing)};
}

// Numbers in summary.json: rounded to a micro-unit so that the file reads well; missing
// values as null.
nlohmann::ordered_json number(double value) {
  if (!std::isfinite(value)) return nullptr;
  return std::round(value * 1e6) / 1e6;
}
nlohmann::ordered_json number(const std::optional<double>& value) { return value ? number(*value) : nlohmann::ordered_json(); }

nlohmann::ordered_json phaseJson(const PhaseEstimate& p) {
  return {{"leg", std::string(name(p.leg))},
          {"reference", std::string(name(p.reference))},
          {"phase", number(p.phase)},
          {"phase_consistency", number(p.consistency)},
          {"samples", p.samples}};
}

nlohmann::ordered_json optionalInt(const std::optional<int>& value) {
  return value ? nlohmann::ordered_json(*value) : nlohmann::ordered_json();
}

nlohmann::ordered_json perturbationJson(const Perturbation& p) {
  nlohmann::ordered_json j = {{"kind", toString(p.kind)}};
  if (p.kind != PerturbationKind::Pull) j["leg"] = std::string(name(p.leg));
  j["from_s"] = number(p.from_s);
  j["to_s"] = number(p.to_s);
  if (p.kind == PerturbationKind::Pull)
    j["velocity_mps"] = {number(p.pull_velocity.x()), number(p.pull_velocity.y()), number(p.pull_velocity.z())};
  return j;
}

nlohmann::ordered_json behaviourJson(const RunSummary& s) {
  using json = nlohmann::ordered_json;
  json j;
  j["leg_means"] = {{"duty_factor", number(s.leg_means.duty_factor)},
                    {"step_period_s", number(s.leg_means.step_period_s)},
                    {"stance_duration_s", number(s.leg_means.stance_duration_s)},
                    {"swing_duration_s", number(s.leg_means.swing_duration_s)}};
  const TurningSummary& t = s.turning;
  json per_second = json::array();
  for (double h : t.heading_per_second_deg) per_second.push_back(number(h));
  j["turning"] = {{"heading_change_deg", number(t.heading_change_deg)},
                  {"heading_rate_deg_per_s", number(t.heading_rate_deg_per_s)},
                  {"yaw_rate_ref_rad_per_s", number(t.yaw_rate_ref_rad_per_s)},
                  {"path_length_m", number(t.path_length_m)},
                  {"curvature_per_m", number(t.curvature_per_m)},
                  {"radius_m", number(t.radius_m)},
                  {"direction", t.direction},
                  {"lateral_drift_m", number(t.lateral_drift_m)},
                  {"heading_per_second_deg", per_second}};
  j["body_height"] = {{"min_m", number(s.body_height.min_m)},
                      {"mean_m", number(s.body_height.mean_m)},
                      {"max_m", number(s.body_height.max_m)},
                      {"min_upright_m", number(s.body_height.min_upright_m)}};
  json recoveries = json::array();
  for (const RecoverySummary& r : s.recoveries) {
    json pairs = json::array();
    for (const PairPhaseChange& p : r.pairs)
      pairs.push_back({{"reference", std::string(name(p.reference))},
                       {"phase_before", number(p.phase_before)},
                       {"consistency_before", number(p.consistency_before)},
                       {"samples_before", p.samples_before}});
    json after = json::array();
    for (const StepAfterPerturbation& a : r.steps_after) {
      json phases = json::array();
      for (const auto& p : a.phases) phases.push_back(number(p));
      after.push_back({{"lift_off_s", number(a.lift_off_s)}, {"phases", phases}, {"normal", a.normal}});
    }
    recoveries.push_back({{"perturbation", perturbationJson(r.perturbation)},
                          {"steps_to_recover", optionalInt(r.steps_to_recover)},
                          {"recovery_time_s", number(r.recovery_time_s)},
                          {"pairs", pairs},
                          {"steps_after", after},
                          {"note", r.note}});
  }
  j["recovery"] = recoveries;
  j["recovery_thresholds"] = {{"phase_tolerance", RecoveryThresholds::kPhaseTolerance},
                              {"confirm_steps", RecoveryThresholds::kConfirmSteps},
                              {"min_reference_samples", RecoveryThresholds::kMinReferenceSamples}};
  json pulls = json::array();
  for (const PullSummary& p : s.pulls)
    pulls.push_back({{"perturbation", perturbationJson(p.perturbation)},
                     {"min_forward_speed_during_mps", number(p.min_forward_speed_during_mps)},
                     {"min_forward_speed_after_mps", number(p.min_forward_speed_after_mps)},
                     {"displacement_during_m", number(p.displacement_during_m)},
                     {"backward_after_m", number(p.backward_after_m)},
                     {"after_s", kAfterPullSeconds}});
  j["pulls"] = pulls;
  j["start"] = {{"walking_on_s", number(s.start.walking_on_s)},
                {"started_from_standing", s.start.started_from_standing},
                {"displacement_before_m", number(s.start.displacement_before_m)},
                {"time_to_walk_s", number(s.start.time_to_walk_s)},
                {"time_to_first_lift_off_s", number(s.start.time_to_first_lift_off_s)},
                {"start_distance_m", kStartDistanceM}};
  j["stand_up"] = {{"last_stand_up_s", number(s.stand_up.last_stand_up_s)},
                   {"fallen_at_end", s.stand_up.fallen_at_end},
                   {"distance_after_stand_up_m", number(s.stand_up.distance_after_stand_up_m)},
                   {"steps_after_stand_up", s.stand_up.steps_after_stand_up}};
  if (s.feet) {
    json by_leg = json::object();
    for (LegId leg : kAllLegs) by_leg[std::string(name(leg))] = number(s.feet->max_stance_height_m[index(leg)]);
    j["stance_foot_height"] = {{"max_m", number(s.feet->max_m)}, {"max_by_leg_m", by_leg}};
    json swing_by_leg = json::object();
    for (LegId leg : kAllLegs)
      swing_by_leg[std::string(name(leg))] = number(s.feet->max_swing_height_m[index(leg)]);
    j["swing_foot_height"] = {{"max_m", number(s.feet->max_swing_m)}, {"max_by_leg_m", swing_by_leg}};
  } else {
    j["stance_foot_height"] = nullptr;
    j["swing_foot_height"] = nullptr;
  }
  return j;
}

std::string fixed(const std::optional<double>& value, int digits) {
  if (!value) return "-";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << *value;
  return s.str();
}

}  // namespace

MotionSummary summariseMotion(const RunRecord& record, const TimeWindow& window) {
  MotionSummary m;
  const auto& body = record.body;
  m.distance_m = xyDistance(body.front(), body.back());
  double yaw_change = 0.0;
  for (std::size_t i = 1; i < body.size(); ++i) {
    m.path_length_m += xyDistance(body[i - 1], body[i]);
    yaw_change += wrapAngle(body[i].roll_pitch_yaw.z() - body[i - 1].roll_pitch_yaw.z());
  }
  m.heading_change_deg = yaw_change * 180.0 / kPi;
  // The speed is the path between positions kSpeedSampleSeconds apart, not from tick to
  // tick: a body that jitters from tick to tick (soft ground moves the stance feet every
  // tick) would otherwise add the jitter to its speed. On a curve the chords lose
  // (1 - cos) of the arc: 4e-4 of it at 0.1 rad per sample.
  double window_path = 0.0;
  std::optional<std::size_t> sampled, last;
  for (std::size_t i = 0; i < body.size(); ++i) {
    const double t = record.secondsSinceStart(body[i].utime);
    if (!window.contains(t)) continue;
    last = i;
    if (sampled && t - record.secondsSinceStart(body[*sampled].utime) < MotionSummary::kSpeedSampleSeconds - 1e-9)
      continue;
    if (sampled) window_path += xyDistance(body[*sampled], body[i]);
    sampled = i;
  }
  if (sampled && last && *last != *sampled) window_path += xyDistance(body[*sampled], body[*last]);
  if (window.duration() > 0.0) m.mean_speed_mps = window_path / window.duration();

  const std::vector<const SupervisorSample*> commands = commandsInForce(record);
  double v_ref_sum = 0.0;
  int walking_ticks = 0, window_ticks = 0;
  for (std::size_t i = 0; i < body.size(); ++i) {
    if (!window.contains(record.secondsSinceStart(body[i].utime))) continue;
    ++window_ticks;
    const SupervisorSample* in_force = commands[i];
    if (in_force && in_force->walking_on) {
      v_ref_sum += in_force->v_ref;
      ++walking_ticks;
    }
  }
  if (walking_ticks > 0) m.v_ref_mps = v_ref_sum / walking_ticks;
  if (window_ticks > 0) m.walking_on_fraction = double(walking_ticks) / window_ticks;
  return m;
}

FallSummary summariseFalls(const RunRecord& record) {
  FallSummary f;
  bool was_fallen = false;
  for (const BodySample& b : record.body) {
    if (b.fallen && !was_fallen) {
      ++f.fall_count;
      if (!f.first_fall_s) f.first_fall_s = record.secondsSinceStart(b.utime);
    }
    was_fallen = b.fallen;
  }
  f.fell = f.fall_count > 0;
  return f;
}

SupportSummary summariseSupport(const RunRecord& record, const GaitTimeline& timeline, const TimeWindow& window) {
  SupportSummary s;
  int counted = 0, ge4 = 0, ge5 = 0, sum = 0;
  for (std::size_t i = 0; i < timeline.size(); ++i) {
    if (!window.contains(timeline.time_s[i])) continue;
    const int n = timeline.legsInStance(i);
    if (n < 0) continue;
    s.min_legs_in_stance = s.min_legs_in_stance ? std::min(*s.min_legs_in_stance, n) : n;
    ++counted;
    sum += n;
    ge4 += n >= 4;
    ge5 += n >= 5;
  }
  if (counted > 0) {
    s.mean_legs_in_stance = double(sum) / counted;
    s.fraction_time_ge4_stance = double(ge4) / counted;
    s.fraction_time_ge5_stance = double(ge5) / counted;
  }
  for (const BodySample& b : record.body) {
    if (!window.contains(record.secondsSinceStart(b.utime)) || b.fallen) continue;
    if (!b.supported) ++s.unsupported_ticks;
    if (std::isfinite(b.stability_margin))
      s.min_stability_margin_m =
          s.min_stability_margin_m ? std::min(*s.min_stability_margin_m, b.stability_margin) : b.stability_margin;
  }
  return s;
}

GaitSummary summariseGait(const RunRecord& record, const GaitTimeline& timeline, const TimeWindow& window) {
  GaitSummary g;
  g.support = summariseSupport(record, timeline, window);
  for (LegId leg : kAllLegs) {
    g.steps[index(leg)] = findSteps(timeline, leg, window.start_s, window.end_s);
    g.legs[index(leg)] = summariseLeg(leg, timeline.source[index(leg)], g.steps[index(leg)]);
  }
  g.coordination = summariseCoordination(g.steps, g.legs, g.support);
  g.leg_means = legMeans(g.legs);
  return g;
}

RunSummary summarise(const RunRecord& record, const AnalysisOptions& options) {
  if (record.body.empty()) throw std::invalid_argument("the run has no body states, so nothing can be analysed");
  if (!(options.skip_s >= 0.0))
    throw std::invalid_argument("skip must be >= 0 s, found " + std::to_string(options.skip_s));
  RunSummary s;
  s.options = options;
  s.ticks = record.body.size();
  s.missing_ticks = record.body.back().tick - record.body.front().tick + 1 - std::int64_t(s.ticks);
  s.duration_s = record.secondsSinceStart(record.body.back().utime);
  s.active_fault_count = record.active_fault_count;
  s.duplicate_ticks = record.duplicate_ticks;
  s.rejected_samples = record.rejected_samples;

  const GaitTimeline timeline = buildGaitTimeline(record, options.stance_source);
  s.tick_period_s = medianSpacing(timeline.time_s);
  s.window.start_s = std::min(options.skip_s, s.duration_s);
  s.window.end_s = s.duration_s;
  if (options.skip_s >= s.duration_s)
    s.warnings.push_back("the gait window is empty: the run lasts " + fixed(s.duration_s, 2) +
                         " s and --skip is " + fixed(options.skip_s, 2) + " s; use a smaller --skip");

  s.motion = summariseMotion(record, s.window);
  s.falls = summariseFalls(record);
  GaitSummary gait = summariseGait(record, timeline, s.window);
  s.support = gait.support;
  s.legs = gait.legs;
  s.coordination = gait.coordination;
  s.leg_means = gait.leg_means;
  const std::array<LegSteps, kLegCount>& steps = gait.steps;
  for (LegId leg : kAllLegs)
    if (timeline.source[index(leg)] == StanceSource::None)
      s.warnings.push_back("leg " + std::string(name(leg)) +
                           " has neither LEG_SENSOR nor LEG_COMMAND messages: its swing/stance is unknown");
  const MetricWindow window{s.window.start_s, s.window.end_s};
  s.turning = summariseTurning(record, window);
  s.body_height = summariseHeight(record, window);
  for (const Perturbation& p : options.perturbations) {
    if (p.kind == PerturbationKind::Pull) {
      s.pulls.push_back(summarisePull(record, p));
    } else {
      s.recoveries.push_back(summariseRecovery(record, steps, p));
      if (!s.recoveries.back().steps_to_recover)
        s.warnings.push_back("recovery after " + toString(p.kind) + " of " + std::string(name(p.leg)) + ": " +
                             s.recoveries.back().note);
    }
  }
  s.start = summariseStart(record, timeline);
  s.stand_up = summariseStandUp(record, timeline);
  if (options.robot) s.feet = summariseFootHeights(record, *options.robot);
  if (s.missing_ticks > 0)
    s.warnings.push_back(std::to_string(s.missing_ticks) +
                         " world ticks are missing from the log (did lcm-logger drop messages?); "
                         "each leg's last state is held over the gaps");
  if (record.supervisor.empty())
    s.warnings.push_back("no SUPERVISOR_COMMAND messages: v_ref_mps is null");
  return s;
}

nlohmann::ordered_json toJson(const RunSummary& s) {
  using json = nlohmann::ordered_json;
  json legs = json::object();
  for (const LegSummary& l : s.legs) {
    legs[std::string(name(l.leg))] = {{"steps", l.steps},
                                      {"cycles", l.cycles},
                                      {"duty_factor", number(l.duty_factor)},
                                      {"step_period_s", number(l.step_period_s)},
                                      {"stance_duration_s", number(l.stance_duration_s)},
                                      {"swing_duration_s", number(l.swing_duration_s)},
                                      {"stance_source", toString(l.stance_source)}};
  }
  json ipsi = json::object(), contra = json::object();
  for (std::size_t i = 0; i < kIpsilateralPairs.size(); ++i)
    ipsi[pairName(kIpsilateralPairs[i])] = phaseJson(s.coordination.evidence.ipsilateral[i]);
  for (std::size_t i = 0; i < kContralateralPairs.size(); ++i)
    contra[pairName(kContralateralPairs[i])] = phaseJson(s.coordination.evidence.contralateral[i]);

  const GaitEvidence& e = s.coordination.evidence;
  json criteria = json::array();
  for (const GaitCriterion& c : s.coordination.gait.criteria)
    criteria.push_back({{"gait", c.gait}, {"met", c.met}, {"why", c.why}});
  using T = GaitThresholds;
  const json thresholds = {{"min_cycles_per_leg", T::kMinCyclesPerLeg},
                           {"wave_min_fraction_ge5_stance", T::kWaveMinFractionGe5},
                           {"tetrapod_min_fraction_ge4_stance", T::kTetrapodMinFractionGe4},
                           {"tetrapod_contralateral_phase", {T::kTetrapodContraMin, T::kTetrapodContraMax}},
                           {"tetrapod_ipsilateral_tolerance", T::kTetrapodIpsiTolerance},
                           {"tripod_ipsilateral_phase", {T::kTripodIpsiMin, T::kTripodIpsiMax}},
                           {"tripod_contralateral_phase", {T::kTripodContraMin, T::kTripodContraMax}},
                           {"tripod_max_mean_duty_factor", T::kTripodMaxMeanDuty},
                           {"min_phase_consistency", T::kMinPhaseConsistency}};

  json out = {
      {"format", "walknet_run_summary/1"},
      {"ticks", s.ticks},
      {"missing_ticks", s.missing_ticks},
      {"duration_s", number(s.duration_s)},
      {"tick_period_s", number(s.tick_period_s)},
      {"skip_s", number(s.options.skip_s)},
      {"window", {{"start_s", number(s.window.start_s)}, {"end_s", number(s.window.end_s)}}},
      {"distance_m", number(s.motion.distance_m)},
      {"path_length_m", number(s.motion.path_length_m)},
      {"mean_speed_mps", number(s.motion.mean_speed_mps)},
      {"v_ref_mps", number(s.motion.v_ref_mps)},
      {"walking_on_fraction", number(s.motion.walking_on_fraction)},
      {"heading_change_deg", number(s.motion.heading_change_deg)},
      {"fell", s.falls.fell},
      {"fall_count", s.falls.fall_count},
      {"first_fall_s", number(s.falls.first_fall_s)},
      {"min_legs_in_stance", s.support.min_legs_in_stance ? json(*s.support.min_legs_in_stance) : json()},
      {"mean_legs_in_stance", number(s.support.mean_legs_in_stance)},
      {"fraction_time_ge4_stance", number(s.support.fraction_time_ge4_stance)},
      {"fraction_time_ge5_stance", number(s.support.fraction_time_ge5_stance)},
      {"min_stability_margin_m", number(s.support.min_stability_margin_m)},
      {"unsupported_ticks", s.support.unsupported_ticks},
      {"legs", legs},
      {"phase", {{"ipsilateral", ipsi}, {"contralateral", contra}}},
      {"metachronal_back_to_front",
       {{"left", s.coordination.back_to_front_left}, {"right", s.coordination.back_to_front_right}}},
      {"gait", s.coordination.gait.gait},
      {"gait_decision",
       {{"min_cycles_per_leg", e.min_cycles_per_leg},
        {"mean_duty_factor", number(e.mean_duty_factor)},
        {"fraction_time_ge4_stance", number(e.fraction_time_ge4_stance)},
        {"fraction_time_ge5_stance", number(e.fraction_time_ge5_stance)},
        {"criteria", criteria},
        {"thresholds", thresholds}}},
      {"active_fault_count", s.active_fault_count},
      {"duplicate_ticks_dropped", s.duplicate_ticks},
      {"rejected_samples", s.rejected_samples},
  };
  const json behaviour = behaviourJson(s);
  for (auto it = behaviour.begin(); it != behaviour.end(); ++it) out[it.key()] = *it;
  out["warnings"] = s.warnings;
  return out;
}

std::string humanSummary(const RunSummary& s) {
  std::ostringstream out;
  out << "run: " << fixed(s.duration_s, 2) << " s, " << s.ticks << " ticks; gait window " << fixed(s.window.start_s, 2)
      << " .. " << fixed(s.window.end_s, 2) << " s\n";
  out << "distance " << fixed(s.motion.distance_m, 3) << " m (path " << fixed(s.motion.path_length_m, 3)
      << " m), heading change " << fixed(s.motion.heading_change_deg, 1) << " deg\n";
  out << "speed " << fixed(s.motion.mean_speed_mps, 3) << " m/s, v_ref " << fixed(s.motion.v_ref_mps, 3) << " m/s\n";
  out << "gait " << s.coordination.gait.gait << ", min legs in stance "
      << (s.support.min_legs_in_stance ? std::to_string(*s.support.min_legs_in_stance) : "-") << ", >= 4 legs "
      << fixed(100.0 * s.support.fraction_time_ge4_stance, 0) << " % of the time, min stability margin "
      << fixed(s.support.min_stability_margin_m, 3) << " m\n";
  out << "fell: " << (s.falls.fell ? "yes, " + std::to_string(s.falls.fall_count) + " time(s), first at " +
                                         fixed(s.falls.first_fall_s, 2) + " s"
                                   : std::string("no"))
      << "\n";
  out << "phases (consistency):";
  const GaitEvidence& e = s.coordination.evidence;
  for (std::size_t i = 0; i < kIpsilateralPairs.size(); ++i)
    out << " " << pairName(kIpsilateralPairs[i]) << " " << fixed(e.ipsilateral[i].phase, 2) << " ("
        << fixed(e.ipsilateral[i].consistency, 2) << ")";
  for (std::size_t i = 0; i < kContralateralPairs.size(); ++i)
    out << " " << pairName(kContralateralPairs[i]) << " " << fixed(e.contralateral[i].phase, 2) << " ("
        << fixed(e.contralateral[i].consistency, 2) << ")";
  out << "; back-to-front wave: left " << (s.coordination.back_to_front_left ? "yes" : "no") << ", right "
      << (s.coordination.back_to_front_right ? "yes" : "no") << "\n";
  out << "leg  steps  duty  period_s\n";
  for (const LegSummary& l : s.legs)
    out << name(l.leg) << "   " << std::setw(5) << l.steps << "  " << std::setw(4) << fixed(l.duty_factor, 2) << "  "
        << fixed(l.step_period_s, 2) << "\n";
  out << "turning: " << s.turning.direction << ", heading " << fixed(s.turning.heading_change_deg, 1) << " deg ("
      << fixed(s.turning.heading_rate_deg_per_s, 2) << " deg/s), radius " << fixed(s.turning.radius_m, 2)
      << " m; body height " << fixed(s.body_height.min_m, 3) << " / " << fixed(s.body_height.mean_m, 3) << " / "
      << fixed(s.body_height.max_m, 3) << " m (min/mean/max)\n";
  for (const RecoverySummary& r : s.recoveries)
    out << "recovery after " << toString(r.perturbation.kind) << " " << name(r.perturbation.leg) << ": "
        << (r.steps_to_recover ? std::to_string(*r.steps_to_recover) + " step(s), " + fixed(r.recovery_time_s, 2) + " s"
                               : "not recovered")
        << "\n";
  for (const PullSummary& p : s.pulls)
    out << "pull " << fixed(p.perturbation.from_s, 2) << ".." << fixed(p.perturbation.to_s, 2)
        << " s: min forward speed after " << fixed(p.min_forward_speed_after_mps, 3) << " m/s, backward after "
        << fixed(p.backward_after_m, 3) << " m\n";
  for (const std::string& w : s.warnings) out << "warning: " << w << "\n";
  return out.str();
}

}  // namespace walknet::analysis
