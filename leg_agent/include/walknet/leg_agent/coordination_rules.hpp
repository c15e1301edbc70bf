#pragma once
// CoordinationRules 1-3 (Cruse et al. 1998, Fig. 2b-d): the shift of this leg's PEP caused by
// its neighbours. Rule 4 (targeting) is the TargetNet; rule4Active says when its input, the
// rostral neighbour's foot, is a place to step to.
//  1: the caudal neighbour's swing (and just after its touch-down, weakly) delays this leg's
//     swing — PEP backwards; also between the two legs of a segment and, in this project,
//     from the rostral leg, so that no two neighbours swing at once (docs/controller.md).
//     A stance leg whose foot has lost the ground carries nothing and counts as swinging:
//     on uneven ground a foot searching down for a lower step must not be left alone with
//     its neighbours' loads.
//  2: the caudal (and contralateral) neighbour's touch-down, shortly after, advances it.
//  3: the rostral (and contralateral) neighbour being in a window of its stance advances it;
//     the contralateral window lies earlier in the sender's stance, where the receiver's
//     swing puts the two legs of a segment half a cycle apart.
// While the leg in front or the leg behind carries nothing (it swings, has lost the ground,
// or fell silent), rules 2 and 3 do not act: their excitation would cancel that neighbour's
// rule 1 and lift this leg with it, two neighbours of one side in the air (added here:
// uneven ground, docs/controller.md).
// A neighbour that is absent exerts no influence; one that fell silent counts for rule 1 as
// swinging (types.hpp, Neighbours).

#include "walknet/leg_agent/parameters.hpp"
#include "walknet/leg_agent/types.hpp"

namespace walknet {

struct PepShift {
  double rule1 = 0, rule2 = 0, rule3 = 0;
  double total() const { return rule1 + rule2 + rule3; }
};

class CoordinationRules {
 public:
  CoordinationRules(LegId leg, const CoordinationParameters& p, double step_length);
  PepShift pepShift(const Neighbours& neighbours) const;
  // Rule 4 steps next to the rostral foot only while that foot stands on the ground in the
  // front part of its step (step position >= rule4_window_start): there it marks where a
  // step should end. A rostral foot far back (a start posture, a leg held at its limit) or
  // in the air would draw the swing short, or backwards; the leg steps to its AEP instead.
  bool rule4Active(const CoordinationSignal& rostral) const;

 private:
  double rule1Activity(const CoordinationSignal& sender) const;
  double rule2Activity(const CoordinationSignal& sender) const;
  // 1 while the sender stands with its step position in [window_end, window_start].
  double rule3Activity(const CoordinationSignal& sender, double window_start, double window_end) const;

  LegId leg_;
  CoordinationParameters p_;
  double scale_;  // step_length / reference_step_length
};

}  // namespace walknet
