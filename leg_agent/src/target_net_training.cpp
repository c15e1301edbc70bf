#include "walknet/leg_agent/target_net_training.hpp"

#include <algorithm>
#include <cmath>

namespace walknet {
namespace {

Eigen::Vector3d stepPoint(const LegGeometry& g, const StepParameters& step, double x_from_aep) {
  return g.insertion + Eigen::Vector3d(step.aep_x[segment(g.leg)] + x_from_aep, sideSign(g.leg) * step.stance_width,
                                       -step.body_height);
}

double logistic(double a) { return 1.0 / (1.0 + std::exp(-a)); }

}  // namespace

std::vector<TargetNetSample> targetNetSamples(const LegGeometry& rostral, const LegGeometry& caudal,
                                              const StepParameters& step, int count, std::mt19937& rng) {
  const LegKinematics rk(rostral), ck(caudal);
  const Eigen::Vector3d shift = stepPoint(caudal, step, 0.0) - stepPoint(rostral, step, -step.step_length / 2);
  std::uniform_real_distribution<double> along(-step.step_length - step.posterior_limit, 0.0);
  std::uniform_real_distribution<double> across(-0.03, 0.03), up(-0.03, 0.03);
  std::vector<TargetNetSample> samples;
  while (static_cast<int>(samples.size()) < count) {
    const Eigen::Vector3d foot = stepPoint(rostral, step, along(rng)) + Eigen::Vector3d(0, across(rng), up(rng));
    const IkSolution r = rk.inverseIdeal(foot);
    TargetNetSample s;
    s.landing_point = foot + shift;
    const IkSolution c = ck.inverseIdeal(s.landing_point);
    if (!r.reachable || !r.within_limits || !c.reachable || !c.within_limits) continue;
    s.rostral_angles = r.angles;
    s.caudal_angles = c.angles;
    samples.push_back(s);
  }
  return samples;
}

TargetNetWeights trainTargetNet(const std::vector<TargetNetSample>& samples, int iterations, std::mt19937& rng) {
  TargetNetWeights w;
  const double n = static_cast<double>(samples.size());
  // Normalise inputs and outputs to zero mean, unit spread.
  Eigen::Vector3d in_mean = Eigen::Vector3d::Zero(), out_mean = Eigen::Vector3d::Zero();
  for (const auto& s : samples) {
    in_mean += s.rostral_angles;
    out_mean += s.caudal_angles;
  }
  in_mean /= n;
  out_mean /= n;
  Eigen::Vector3d in_var = Eigen::Vector3d::Zero(), out_var = Eigen::Vector3d::Zero();
  for (const auto& s : samples) {
    in_var += (s.rostral_angles - in_mean).cwiseAbs2();
    out_var += (s.caudal_angles - out_mean).cwiseAbs2();
  }
  w.input_offset = in_mean;
  w.output_offset = out_mean;
  w.input_scale = (in_var / n).cwiseSqrt().cwiseMax(1e-6);
  w.output_scale = (out_var / n).cwiseSqrt().cwiseMax(1e-6);

  std::normal_distribution<double> init(0.0, 0.5);
  for (int i = 0; i < 9; ++i) {
    w.hidden_weights(i) = init(rng);
    w.output_weights(i) = init(rng);
  }
  // Full-batch gradient descent with Adam on the mean squared error of the normalised angles.
  constexpr int kParams = 24;
  auto pack = [&](Eigen::Matrix<double, kParams, 1>& v) {
    v << Eigen::Map<Eigen::Matrix<double, 9, 1>>(w.hidden_weights.data()), w.hidden_bias,
        Eigen::Map<Eigen::Matrix<double, 9, 1>>(w.output_weights.data()), w.output_bias;
  };
  auto unpack = [&](const Eigen::Matrix<double, kParams, 1>& v) {
    Eigen::Map<Eigen::Matrix<double, 9, 1>>(w.hidden_weights.data()) = v.segment<9>(0);
    w.hidden_bias = v.segment<3>(9);
    Eigen::Map<Eigen::Matrix<double, 9, 1>>(w.output_weights.data()) = v.segment<9>(12);
    w.output_bias = v.segment<3>(21);
  };
  Eigen::Matrix<double, kParams, 1> theta, m = decltype(theta)::Zero(), v = decltype(theta)::Zero();
  pack(theta);
  constexpr double lr = 0.01, b1 = 0.9, b2 = 0.999, eps = 1e-8;
  for (int it = 1; it <= iterations; ++it) {
    Eigen::Matrix3d g_wh = Eigen::Matrix3d::Zero(), g_wo = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g_bh = Eigen::Vector3d::Zero(), g_bo = Eigen::Vector3d::Zero();
    for (const auto& s : samples) {
      const Eigen::Vector3d x = (s.rostral_angles - w.input_offset).cwiseQuotient(w.input_scale);
      const Eigen::Vector3d t = (s.caudal_angles - w.output_offset).cwiseQuotient(w.output_scale);
      const Eigen::Vector3d h = (w.hidden_weights * x + w.hidden_bias).unaryExpr(&logistic);
      const Eigen::Vector3d e = w.output_weights * h + w.output_bias - t;
      g_wo += e * h.transpose();
      g_bo += e;
      const Eigen::Vector3d dh = (w.output_weights.transpose() * e).cwiseProduct(h.cwiseProduct(Eigen::Vector3d::Ones() - h));
      g_wh += dh * x.transpose();
      g_bh += dh;
    }
    Eigen::Matrix<double, kParams, 1> grad;
    grad << Eigen::Map<Eigen::Matrix<double, 9, 1>>(g_wh.data()), g_bh, Eigen::Map<Eigen::Matrix<double, 9, 1>>(g_wo.data()), g_bo;
    grad *= 2.0 / n;
    m = b1 * m + (1 - b1) * grad;
    v = b2 * v + (1 - b2) * grad.cwiseAbs2();
    const auto m_hat = m / (1 - std::pow(b1, it));
    const auto v_hat = v / (1 - std::pow(b2, it));
    theta -= lr * m_hat.cwiseQuotient((v_hat.cwiseSqrt().array() + eps).matrix());
    unpack(theta);
  }
  return w;
}

LandingError landingError(const TargetNet& net, const LegGeometry& caudal, const std::vector<TargetNetSample>& samples) {
  const LegKinematics ck(caudal);
  LandingError e;
  for (const auto& s : samples) {
    const double d = (ck.footPosition(net.target(s.rostral_angles)) - s.landing_point).norm();
    e.mean += d;
    e.max = std::max(e.max, d);
  }
  e.mean /= static_cast<double>(samples.size());
  return e;
}

}  // namespace walknet
