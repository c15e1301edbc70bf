#include "walknet/sim_kinematic/world.hpp"

#include <sstream>
#include <stdexcept>

#include "walknet/kinematics/leg_kinematics.hpp"

namespace walknet {

JointAngles startPostureAngles(const RobotGeometry& robot, LegId leg, const Eigen::Vector3d& foot) {
  const LegGeometry& g = robot.leg(leg);
  const IkSolution ik = LegKinematics(g).inverse(foot);
  if (ik.reachable && ik.within_limits) return ik.angles;
  const Eigen::Vector3d offset = foot - g.insertion;
  std::ostringstream msg;
  msg << "start posture: leg " << name(leg) << " of robot '" << robot.name << "' cannot put its foot at ("
      << offset.x() << ", " << offset.y() << ", " << offset.z() << ") m from its insertion "
      << (ik.reachable ? "within its joint limits" : "at all") << "; change world.start (height, stance_width, foot_x."
      << name(leg) << ") in the scenario";
  throw std::invalid_argument(msg.str());
}

}  // namespace walknet
