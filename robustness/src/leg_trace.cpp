#include "walknet/robustness/leg_trace.hpp"

#include <cstdio>
#include <sstream>
#include <vector>

namespace walknet::robustness {
namespace {

struct Row {
  std::int64_t tick = 0;  // the world's steps taken: the command of tick - 1 moved it
  double t = 0.0;
  LegOutput leg;
  double ground = 0.0, body_z = 0.0;
};

const char* stateName(analysis::ControllerState s) {
  switch (s) {
    case analysis::ControllerState::Stance: return "stance";
    case analysis::ControllerState::Swing: return "swing";
    case analysis::ControllerState::Standing: return "standing";
  }
  return "?";
}

}  // namespace

std::string legTraceCsv(const ClosedLoopSetup& setup, LegId leg) {
  std::vector<Row> rows;
  const analysis::RunRecord record = runClosedLoop(setup, [&](const World& w) {
    const LegOutput& o = w.leg(leg);
    rows.push_back({w.tick(), w.time(), o, w.terrain().surfaceHeight(o.foot_world.x(), o.foot_world.y()),
                    w.body().pose.translation.z()});
  });
  std::ostringstream out;
  out << "t_s,state,contact,load_n,alpha,beta,gamma,foot_x,foot_y,foot_z,ground_z,r1,r2,r3,r4,body_z\n";
  const auto& commands = record.command(leg);
  std::size_t c = 0;
  char line[320];
  for (const Row& r : rows) {
    while (c < commands.size() && commands[c].tick < r.tick - 1) ++c;
    const char* state = c < commands.size() && commands[c].tick == r.tick - 1 ? stateName(commands[c].state) : "";
    const LegOutput& o = r.leg;
    std::snprintf(line, sizeof line,
                  "%.3f,%s,%d,%.2f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.0f,%.0f,%.0f,%.0f,%.4f\n", r.t, state,
                  o.ground_contact ? 1 : 0, o.load, o.angles[0], o.angles[1], o.angles[2], o.foot_world.x(),
                  o.foot_world.y(), o.foot_world.z(), r.ground, o.obstacle[0], o.obstacle[1], o.obstacle[2],
                  o.obstacle[3], r.body_z);
    out << line;
  }
  return out.str();
}

}  // namespace walknet::robustness
