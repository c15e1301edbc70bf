#include "walknet/sim_mujoco/mujoco_world.hpp"
#include <cstdio>
using namespace walknet;
int main(int argc, char** argv) {
  WorldConfig c;
  MujocoWorld w(loadRobotGeometry(defaultRobotFile()), c);
  std::printf("mass %.3f h0 %.4f stance %d fallen %d\n", w.totalMass(), w.body().height, w.body().legs_in_stance, w.body().fallen);
  for (LegId l : kAllLegs) std::printf("%s load %.1f q %.3f %.3f %.3f tgt %.3f %.3f %.3f tau %.2f %.2f %.2f\n", name(l).data(), w.leg(l).load, w.leg(l).angles[0], w.leg(l).angles[1], w.leg(l).angles[2], w.jointTarget(l)[0], w.jointTarget(l)[1], w.jointTarget(l)[2], w.jointTorque(l)[0], w.jointTorque(l)[1], w.jointTorque(l)[2]);
  LegCommands cmd;
  for (int k = 0; k < 200; ++k) w.step(cmd);
  std::printf("after 2 s h %.4f stance %d fallen %d x %.4f\n", w.body().height, w.body().legs_in_stance, w.body().fallen, w.body().pose.translation.x());
}
