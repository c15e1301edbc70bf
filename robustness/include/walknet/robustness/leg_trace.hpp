#pragma once
// One leg of a closed-loop run step by step, as CSV: what the world did with it (contact,
// load, joint angles, where its foot is and the ground's height under it, the obstacle
// inputs r1..r4) beside the controller's state, and the body's height. For finding out why
// an episode stalled or fell (walknet_robustness --trace LEG); a run is deterministic, so
// the trace is of the very episode the benchmark judged.

#include <string>

#include "walknet/legs.hpp"
#include "walknet/robustness/closed_loop.hpp"

namespace walknet::robustness {

// Runs `setup` and returns the header line and one line per world step:
// t_s (simulated time after the step), state (stance, swing or standing: the command that
// moved the leg in this step), contact, load_n, alpha, beta, gamma [rad], foot_x, foot_y,
// foot_z [m, world], ground_z (the terrain's surface under the foot) [m], r1..r4, body_z [m].
std::string legTraceCsv(const ClosedLoopSetup& setup, LegId leg);

}  // namespace walknet::robustness
