#include "walknet/leg_agent/coordination_rules.hpp"

namespace walknet {

CoordinationRules::CoordinationRules(LegId leg, const CoordinationParameters& p, double step_length)
    : leg_(leg), p_(p), scale_(step_length / p.reference_step_length) {}

double CoordinationRules::rule1Activity(const CoordinationSignal& s) const {
  if (s.state == LegState::Swing || (s.state == LegState::Stance && !s.ground_contact)) return 1.0;
  if (s.state == LegState::Stance && s.seconds_in_state < p_.rule1_hold) return p_.rule1_after_touch_down;
  return 0.0;
}

double CoordinationRules::rule2Activity(const CoordinationSignal& s) const {
  const bool in_window =
      s.state == LegState::Stance && s.seconds_in_state >= p_.rule2_start && s.seconds_in_state < p_.rule2_end;
  return in_window ? 1.0 : 0.0;
}

double CoordinationRules::rule3Activity(const CoordinationSignal& s, double window_start, double window_end) const {
  const bool in_window = s.state == LegState::Stance && s.step_position <= window_start && s.step_position >= window_end;
  return in_window ? 1.0 : 0.0;
}

bool CoordinationRules::rule4Active(const CoordinationSignal& s) const {
  return s.state == LegState::Stance && s.ground_contact && s.step_position >= p_.rule4_window_start;
}

PepShift CoordinationRules::pepShift(const Neighbours& n) const {
  PepShift shift;
  const int seg = segment(leg_);
  // A silent neighbour inhibits as a swinging one (Neighbours): its foot may be in the air.
  auto rule1 = [&](const std::optional<CoordinationSignal>& s, bool silent) {
    return s ? rule1Activity(*s) : silent ? 1.0 : 0.0;
  };
  const double caudal_rule1 = rule1(n.caudal, n.caudal_silent), rostral_rule1 = rule1(n.rostral, n.rostral_silent);
  shift.rule1 = p_.rule1_ipsilateral * caudal_rule1 + p_.rule1_rostral * rostral_rule1 +
                p_.rule1_contralateral * rule1(n.contralateral, n.contralateral_silent);
  // Rule 2 comes from the caudal leg; rule 3 from the rostral leg; both from the other leg
  // of the segment. Neither acts while the leg in front or behind carries nothing (rule 1
  // at full activity): on tiles rule 2 from two touch-downs and rule 3 together outweighed
  // the rule 1 of a swinging rostral leg, and the leg lifted with it (docs/controller.md).
  const bool ipsilateral_neighbour_carries_nothing = caudal_rule1 >= 1.0 || rostral_rule1 >= 1.0;
  if (!ipsilateral_neighbour_carries_nothing) {
    if (n.caudal) shift.rule2 += p_.rule2_ipsilateral * rule2Activity(*n.caudal);
    if (n.rostral)
      shift.rule3 +=
          p_.rule3_ipsilateral[seg] * rule3Activity(*n.rostral, p_.rule3_window_start, p_.rule3_window_end);
    if (n.contralateral) {
      shift.rule2 += p_.rule2_contralateral * rule2Activity(*n.contralateral);
      shift.rule3 += p_.rule3_contralateral[seg] * rule3Activity(*n.contralateral, p_.rule3_contralateral_window_start,
                                                                  p_.rule3_contralateral_window_end);
    }
  }
  shift.rule1 *= scale_;
  shift.rule2 *= scale_;
  shift.rule3 *= scale_;
  return shift;
}

}  // namespace walknet
