#include "walknet/analysis/coordination_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "walknet/kinematics/angles.hpp"

namespace walknet::analysis {
namespace {

constexpr double kTwoPi = 2.0 * kPi;

bool within(const std::optional<double>& value, double lo, double hi) {
  return value && *value >= lo && *value <= hi;
}

// A consistent phase inside [lo, hi].
bool phaseWithin(const PhaseEstimate& p, double lo, double hi) {
  return p.consistency >= GaitThresholds::kMinPhaseConsistency && within(p.phase, lo, hi);
}

std::string describe(const std::optional<double>& value) {
  if (!value) return "none";
  std::ostringstream s;
  s.precision(3);
  s << *value;
  return s.str();
}

// "[0.33 (0.98), ...]": each phase with its consistency.
template <std::size_t N>
std::string describeAll(const std::array<PhaseEstimate, N>& phases) {
  std::string out = "[";
  for (std::size_t i = 0; i < N; ++i)
    out += (i ? ", " : "") + describe(phases[i].phase) + " (" + describe(phases[i].consistency) + ")";
  return out + "]";
}

}  // namespace

std::vector<PhaseSample> phaseSamples(const LegSteps& leg_steps, const LegSteps& reference_steps) {
  std::vector<PhaseSample> samples;
  const std::vector<double>& ref = reference_steps.lift_offs;
  for (double t : leg_steps.lift_offs) {
    // The reference cycle that contains t: a_k <= t < a_(k+1).
    const auto next = std::upper_bound(ref.begin(), ref.end(), t);
    if (next == ref.begin() || next == ref.end()) continue;
    const double a_k = *(next - 1);
    const double period = *next - a_k;
    if (period <= 0.0) continue;
    samples.push_back({t, (t - a_k) / period});
  }
  return samples;
}

PhaseEstimate relativePhase(LegId leg, const LegSteps& leg_steps, LegId reference, const LegSteps& reference_steps) {
  PhaseEstimate estimate;
  estimate.leg = leg;
  estimate.reference = reference;
  double sum_cos = 0.0, sum_sin = 0.0;
  for (const PhaseSample& sample : phaseSamples(leg_steps, reference_steps)) {
    sum_cos += std::cos(kTwoPi * sample.phase);
    sum_sin += std::sin(kTwoPi * sample.phase);
    ++estimate.samples;
  }
  if (estimate.samples == 0) return estimate;
  estimate.consistency = std::hypot(sum_cos, sum_sin) / estimate.samples;
  double phase = std::atan2(sum_sin, sum_cos) / kTwoPi;
  if (phase < 0.0) phase += 1.0;
  if (phase >= 1.0) phase -= 1.0;  // atan2 rounding at exactly -0 or 2 pi
  estimate.phase = phase;
  return estimate;
}

std::string pairName(const LegPair& pair) { return std::string(name(pair.leg)) + "-" + std::string(name(pair.reference)); }

bool metachronalBackToFront(const PhaseEstimate& rostral_pair, const PhaseEstimate& caudal_pair) {
  auto lagging = [](const PhaseEstimate& p) {
    return within(p.phase, kWaveLagMin, kWaveLagMax) && p.consistency >= kWaveMinConsistency;
  };
  return lagging(rostral_pair) && lagging(caudal_pair);
}

GaitDecision classifyGait(const GaitEvidence& e) {
  using T = GaitThresholds;
  GaitDecision decision;
  const bool enough_steps = e.min_cycles_per_leg >= T::kMinCyclesPerLeg;
  const std::string steps_text = "fewest complete cycles of a leg " + std::to_string(e.min_cycles_per_leg) +
                                 (enough_steps ? " >= " : " < ") + std::to_string(T::kMinCyclesPerLeg);
  auto percent = [](double f) { return describe(100.0 * f) + " %"; };

  {
    GaitCriterion wave{"wave", false, ""};
    wave.met = enough_steps && e.fraction_time_ge5_stance >= T::kWaveMinFractionGe5;
    wave.why = steps_text + "; >= 5 legs down " + percent(e.fraction_time_ge5_stance) + " of the time (needs >= " +
               percent(T::kWaveMinFractionGe5) + ")";
    decision.criteria.push_back(wave);
  }
  {
    GaitCriterion tetrapod{"tetrapod", false, ""};
    const bool support = e.fraction_time_ge4_stance >= T::kTetrapodMinFractionGe4;
    const bool contra = std::all_of(e.contralateral.begin(), e.contralateral.end(), [](const PhaseEstimate& p) {
      return phaseWithin(p, T::kTetrapodContraMin, T::kTetrapodContraMax);
    });
    const bool ipsi = std::all_of(e.ipsilateral.begin(), e.ipsilateral.end(), [](const PhaseEstimate& p) {
      return phaseWithin(p, 1.0 / 3.0 - T::kTetrapodIpsiTolerance, 1.0 / 3.0 + T::kTetrapodIpsiTolerance) ||
             phaseWithin(p, 2.0 / 3.0 - T::kTetrapodIpsiTolerance, 2.0 / 3.0 + T::kTetrapodIpsiTolerance);
    });
    tetrapod.met = enough_steps && support && contra && ipsi;
    tetrapod.why = steps_text + "; >= 4 legs down " + percent(e.fraction_time_ge4_stance) + " (needs >= " +
                   percent(T::kTetrapodMinFractionGe4) + "); contralateral phases " +
                   describeAll(e.contralateral) + (contra ? " all" : " not all") + " in [" +
                   describe(T::kTetrapodContraMin) + ", " + describe(T::kTetrapodContraMax) +
                   "]; ipsilateral phases " + describeAll(e.ipsilateral) + (ipsi ? " all" : " not all") +
                   " within " + describe(T::kTetrapodIpsiTolerance) + " of 1/3 or 2/3 (consistency >= " + describe(T::kMinPhaseConsistency) + ")";
    decision.criteria.push_back(tetrapod);
  }
  {
    GaitCriterion tripod{"tripod", false, ""};
    const bool contra = std::all_of(e.contralateral.begin(), e.contralateral.end(), [](const PhaseEstimate& p) {
      return phaseWithin(p, T::kTripodContraMin, T::kTripodContraMax);
    });
    const bool ipsi = std::all_of(e.ipsilateral.begin(), e.ipsilateral.end(), [](const PhaseEstimate& p) {
      return phaseWithin(p, T::kTripodIpsiMin, T::kTripodIpsiMax);
    });
    const bool duty = e.mean_duty_factor && *e.mean_duty_factor < T::kTripodMaxMeanDuty;
    tripod.met = enough_steps && contra && ipsi && duty;
    tripod.why = steps_text + "; ipsilateral phases " + describeAll(e.ipsilateral) +
                 (ipsi ? " all" : " not all") + " in [" + describe(T::kTripodIpsiMin) + ", " +
                 describe(T::kTripodIpsiMax) + "]; contralateral phases " + describeAll(e.contralateral) +
                 (contra ? " all" : " not all") + " in [" + describe(T::kTripodContraMin) + ", " +
                 describe(T::kTripodContraMax) + "]; mean duty factor " + describe(e.mean_duty_factor) +
                 " (needs < " + describe(T::kTripodMaxMeanDuty) + "); phases need consistency >= " +
                 describe(T::kMinPhaseConsistency);
    decision.criteria.push_back(tripod);
  }
  decision.gait = "irregular";
  for (const GaitCriterion& c : decision.criteria) {
    if (c.met) {
      decision.gait = c.gait;
      break;
    }
  }
  return decision;
}

}  // namespace walknet::analysis
