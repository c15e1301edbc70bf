#include "walknet/sim_mujoco/mujoco_world.hpp"
#include <cstdio>
using namespace walknet;
int main() {
  MujocoWorld world(loadRobotGeometry(defaultRobotFile()), WorldConfig{});
  LegCommands c{}; c[1].valid = true; c[1].velocity = JointAngles(0, 1.0, 0);
  for (int k = 0; k < 25; ++k) { world.step(c); auto& l = world.leg(LegId::L2); std::printf("lift %d b %.3f v %.3f err %.3f load %.1f c %d\n", k, l.angles[1], l.velocity[1], world.jointTarget(LegId::L2)[1]-l.angles[1], l.load, l.ground_contact); }
  c[1].velocity = JointAngles(0.5, 0, 0);
  for (int k = 0; k < 60; k+=1) { world.step(c); auto& l = world.leg(LegId::L2); if (k%4==0) std::printf("swing %d a %.3f v %.3f err %.4f tau %.3f roll %.4f pitch %.4f\n", k, l.angles[0], l.velocity[0], world.jointTarget(LegId::L2)[0]-l.angles[0], world.jointTorque(LegId::L2)[0], world.body().roll_pitch_yaw[0], world.body().roll_pitch_yaw[1]); }
}
