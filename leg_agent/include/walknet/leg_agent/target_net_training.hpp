#pragma once
// Off-line training of the TargetNet of one caudal leg from the two legs' kinematics
// (Cruse et al. 1998: "trained off-line"; Dean 1990). The rostral foot is sampled over the
// region it occupies in stance; the desired landing point of the caudal foot is the rostral
// foot displaced by the vector that takes the rostral leg's mid-stance point to the caudal
// leg's AEP, so that the caudal leg lands at its AEP when the rostral leg is in mid-stance
// and proportionally further back or forward otherwise.

#include <random>
#include <vector>

#include "walknet/kinematics/leg_kinematics.hpp"
#include "walknet/leg_agent/parameters.hpp"
#include "walknet/leg_agent/target_net.hpp"

namespace walknet {

struct TargetNetSample {
  JointAngles rostral_angles;
  Eigen::Vector3d landing_point;  // desired caudal foot position, body frame [m]
  JointAngles caudal_angles;      // IK of landing_point
};

struct LandingError {
  double mean = 0, max = 0;  // distance between desired and reached caudal foot [m]
};

std::vector<TargetNetSample> targetNetSamples(const LegGeometry& rostral, const LegGeometry& caudal,
                                              const StepParameters& step, int count, std::mt19937& rng);

TargetNetWeights trainTargetNet(const std::vector<TargetNetSample>& samples, int iterations, std::mt19937& rng);

LandingError landingError(const TargetNet& net, const LegGeometry& caudal, const std::vector<TargetNetSample>& samples);

}  // namespace walknet
