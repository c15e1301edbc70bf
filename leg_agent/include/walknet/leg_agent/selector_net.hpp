#pragma once
// SelectorNet (Cruse et al. 1998, Fig. 4): decides between swing (return stroke, RS) and
// stance (power stroke, PS). Two units with positive feedback onto themselves and a
// clipping nonlinearity; RS is set at the posterior extreme position and held until ground
// contact, PS is set by ground contact and held until the PEP:
//   RS' = clip(RS + 2 PEP - 2 GC', 0, 1)
//   PS' = clip(PS + 2 GC' - 2 PEP - RS, 0, 1)
// GC' is ground contact, ignored while the "swing starter" runs after a lift-off decision, so
// that a leg whose foot has not left the ground yet does not fall straight back into stance.

namespace walknet {

class SelectorNet {
 public:
  explicit SelectorNet(double swing_starter_duration) : starter_duration_(swing_starter_duration) {}

  // behind_pep: the foot is at or behind the (shifted) PEP and walking is on.
  void update(bool behind_pep, bool ground_contact, double dt);

  bool swinging() const { return rs_ > 0.5; }
  double rs() const { return rs_; }
  double ps() const { return ps_; }

  // A leg that lies on the ground or has just been placed: stance if the foot touches,
  // swing (towards the AEP) if it is in the air.
  void reset(bool ground_contact);

 private:
  double starter_duration_;
  double starter_left_ = 0.0;  // [s]
  double rs_ = 0.0;
  double ps_ = 1.0;
};

}  // namespace walknet
