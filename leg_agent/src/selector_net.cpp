#include "walknet/leg_agent/selector_net.hpp"

#include <algorithm>

namespace walknet {
namespace {
double clip01(double x) { return std::clamp(x, 0.0, 1.0); }
}  // namespace

void SelectorNet::update(bool behind_pep, bool ground_contact, double dt) {
  const double pep = (behind_pep && !swinging()) ? 1.0 : 0.0;
  if (pep > 0) starter_left_ = starter_duration_;
  const double gc = (ground_contact && starter_left_ <= 0) ? 1.0 : 0.0;
  const double rs = clip01(rs_ + 2 * pep - 2 * gc);
  const double ps = clip01(ps_ + 2 * gc - 2 * pep - rs_);
  rs_ = rs;
  ps_ = ps;
  starter_left_ = std::max(0.0, starter_left_ - dt);
}

void SelectorNet::reset(bool ground_contact) {
  rs_ = ground_contact ? 0.0 : 1.0;
  ps_ = ground_contact ? 1.0 : 0.0;
  starter_left_ = 0.0;
}

}  // namespace walknet
