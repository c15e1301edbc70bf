#pragma once
// How the legs step relative to each other: phases between neighbours, the direction of
// the metachronal wave, and the gait name derived from them (Cruse et al. 1998, Fig. 1;
// docs/model.md, "Behaviour targets"; definitions in docs/analysis.md).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "walknet/analysis/gait_timeline.hpp"

namespace walknet::analysis {

// Phase of `leg` relative to `reference`: for every lift-off of `leg` at t, with the
// reference's lift-offs a_k <= t < a_(k+1), the sample (t - a_k) / (a_(k+1) - a_k); the
// samples are averaged on the circle (a phase of 0.95 and one of 0.05 average to 0).
struct PhaseEstimate {
  LegId leg = LegId::L1;
  LegId reference = LegId::L1;
  std::optional<double> phase;  // circular mean in [0, 1); empty without samples
  double consistency = 0.0;     // mean resultant length, 1 = always the same phase
  int samples = 0;
};

// One lift-off of `leg` at time_s and its phase in [0, 1) within the reference's cycle.
struct PhaseSample {
  double time_s = 0.0;
  double phase = 0.0;
};
std::vector<PhaseSample> phaseSamples(const LegSteps& leg_steps, const LegSteps& reference_steps);
PhaseEstimate relativePhase(LegId leg, const LegSteps& leg_steps, LegId reference, const LegSteps& reference_steps);

// The pairs the summary reports, as (leg, reference). Ipsilateral: the rostral leg
// relative to its caudal neighbour, so a back-to-front metachronal wave with the rostral
// leg lifting a third of a cycle after the caudal one gives 1/3. Contralateral: the right
// leg relative to the left leg of the same segment.
struct LegPair {
  LegId leg;
  LegId reference;
};
inline constexpr std::array<LegPair, 4> kIpsilateralPairs = {
    LegPair{LegId::L1, LegId::L2}, LegPair{LegId::L2, LegId::L3}, LegPair{LegId::R1, LegId::R2},
    LegPair{LegId::R2, LegId::R3}};
inline constexpr std::array<LegPair, 3> kContralateralPairs = {
    LegPair{LegId::R1, LegId::L1}, LegPair{LegId::R2, LegId::L2}, LegPair{LegId::R3, LegId::L3}};
// "L1-L2": the leg's name, then the reference's.
std::string pairName(const LegPair& pair);

// A metachronal wave runs back to front on a side when on both ipsilateral pairs the
// rostral leg lifts off between kWaveLagMin and kWaveLagMax of a cycle after its caudal
// neighbour, consistently (phase_consistency >= kWaveMinConsistency).
inline constexpr double kWaveLagMin = 0.05;
inline constexpr double kWaveLagMax = 0.45;
inline constexpr double kWaveMinConsistency = 0.5;
bool metachronalBackToFront(const PhaseEstimate& rostral_pair, const PhaseEstimate& caudal_pair);

// Thresholds of the gait decision (docs/analysis.md, "gait").
struct GaitThresholds {
  static constexpr int kMinCyclesPerLeg = 2;           // fewer: too little walking to name a gait
  static constexpr double kWaveMinFractionGe5 = 0.90;  // wave: >= 5 legs down this much of the time
  static constexpr double kTetrapodMinFractionGe4 = 0.90;  // tetrapod: >= 4 legs down
  static constexpr double kTetrapodContraMin = 0.35, kTetrapodContraMax = 0.65;
  static constexpr double kTetrapodIpsiTolerance = 0.10;   // around 1/3 or 2/3
  static constexpr double kTripodIpsiMin = 0.40, kTripodIpsiMax = 0.60;
  static constexpr double kTripodContraMin = 0.40, kTripodContraMax = 0.60;
  static constexpr double kTripodMaxMeanDuty = 0.65;
  // A phase counts only if it is consistent (mean resultant length), so that a random
  // pattern whose phases happen to average near 0.5 is not called a tripod.
  static constexpr double kMinPhaseConsistency = 0.5;
};

// The numbers the gait decision is made from.
struct GaitEvidence {
  int min_cycles_per_leg = 0;
  std::optional<double> mean_duty_factor;
  double fraction_time_ge4_stance = 0.0;
  double fraction_time_ge5_stance = 0.0;
  std::array<PhaseEstimate, kIpsilateralPairs.size()> ipsilateral{};
  std::array<PhaseEstimate, kContralateralPairs.size()> contralateral{};
};

struct GaitCriterion {
  std::string gait;
  bool met = false;
  std::string why;  // one line: the numbers that decided
};

struct GaitDecision {
  std::string gait;  // "wave", "tetrapod", "tripod" or "irregular"
  std::vector<GaitCriterion> criteria;  // in the order they were tried
};

// Tried in this order, first match wins: wave, tetrapod, tripod; otherwise irregular.
// Wave comes first because a slow gait with >= 5 legs down also meets the tetrapod test.
GaitDecision classifyGait(const GaitEvidence& evidence);

}  // namespace walknet::analysis
