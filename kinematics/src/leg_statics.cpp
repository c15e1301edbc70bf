#include "walknet/kinematics/leg_statics.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace walknet {

std::vector<double> staticSupportForces(const std::vector<Eigen::Vector2d>& feet, const Eigen::Vector2d& com,
                                        double weight) {
  const int n = static_cast<int>(feet.size());
  std::vector<double> f(feet.size(), n > 0 ? weight / n : 0.0);
  if (n < 3) return f;
  Eigen::MatrixXd a(3, n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& p = feet[static_cast<std::size_t>(i)];
    a.col(i) << 1.0, p.x() - com.x(), p.y() - com.y();
  }
  const Eigen::Matrix3d aat = a * a.transpose();
  // Feet on a line (or one point): no moment balance across it.
  if (!(std::abs(aat.determinant()) > 1e-12)) return f;
  const Eigen::VectorXd solved = a.transpose() * aat.ldlt().solve(Eigen::Vector3d(weight, 0.0, 0.0));
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += (f[static_cast<std::size_t>(i)] = std::max(0.0, solved[i]));
  if (sum > 0.0)
    for (double& x : f) x *= weight / sum;
  return f;
}

}  // namespace walknet
