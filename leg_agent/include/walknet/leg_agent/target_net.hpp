#pragma once
// TargetNet (rule 4; Cruse et al. 1998, Fig. 4, after Dean 1990): a 3-3-3 feed-forward net
// with logistic hidden units that maps the rostral neighbour's joint angles directly to this
// leg's swing-target angles, so that this leg lands relative to where the rostral leg stands,
// with no explicit computation of either foot position. Trained off-line from the two legs'
// kinematics (leg_agent/tools/train_target_net.cpp); weights in config/target_net.yaml.

#include <array>
#include <string>
#include <vector>

#include "walknet/kinematics/geometry.hpp"
#include "walknet/legs.hpp"

namespace walknet {

class ConfigNode;

struct TargetNetWeights {
  Eigen::Matrix3d hidden_weights = Eigen::Matrix3d::Zero();
  Eigen::Vector3d hidden_bias = Eigen::Vector3d::Zero();
  Eigen::Matrix3d output_weights = Eigen::Matrix3d::Zero();
  Eigen::Vector3d output_bias = Eigen::Vector3d::Zero();
  // Inputs and outputs are normalised: x_n = (x - offset) / scale.
  Eigen::Vector3d input_offset = Eigen::Vector3d::Zero(), input_scale = Eigen::Vector3d::Ones();
  Eigen::Vector3d output_offset = Eigen::Vector3d::Zero(), output_scale = Eigen::Vector3d::Ones();
};

class TargetNet {
 public:
  explicit TargetNet(TargetNetWeights w) : w_(std::move(w)) {}
  JointAngles target(const JointAngles& rostral_angles) const;
  const TargetNetWeights& weights() const { return w_; }

 private:
  TargetNetWeights w_;
};

// The weights for each caudal leg (L2, L3, R2, R3) from config/target_net.yaml.
struct TargetNetSet {
  std::array<std::optional<TargetNet>, kLegCount> for_leg;  // empty for the front legs
};
TargetNetSet loadTargetNets(const std::string& file);
std::string targetNetsToYaml(const std::array<std::optional<TargetNetWeights>, kLegCount>& nets,
                             const std::string& header_comment);

}  // namespace walknet
