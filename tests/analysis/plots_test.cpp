// The pictures: stance feet in the world from body pose and leg angles, the gait
// diagram's bars and rows, the trajectory's equal axis scaling, and fall markers.
#include <gtest/gtest.h>

#include <regex>

#include "synthetic_run.hpp"
#include "walknet/analysis/plots.hpp"
#include "walknet/kinematics/angles.hpp"
#include "walknet/kinematics/body_fit.hpp"
#include "walknet/kinematics/geometry.hpp"
#include "walknet/kinematics/leg_kinematics.hpp"

namespace walknet::analysis {
namespace {

RobotGeometry robot() { return loadRobotGeometry(std::string(WALKNET_SOURCE_DIR) + "/config/robots/stick_insect.yaml"); }

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(FootPoints, PlacesFeetByBodyPoseAndForwardKinematics) {
  RunRecordBuilder b;
  BodySample body;
  body.tick = 3;
  body.utime = 30'000;
  body.position = Eigen::Vector3d(1.0, 2.0, 0.2);
  body.roll_pitch_yaw = Eigen::Vector3d(0.0, 0.0, kPi / 2);  // facing +y
  b.addBody(body);
  LegSensorSample s;
  s.tick = 3;
  s.utime = 30'000;
  s.angles = JointAngles(0.1, -0.3, 0.2);
  s.ground_contact = true;
  b.addSensor(LegId::R2, s);
  s.ground_contact = false;
  b.addSensor(LegId::L1, s);  // swinging: not a stance point
  const RunRecord record = std::move(b).build();
  const RobotGeometry geometry = robot();

  const auto feet = footPoints(record, geometry, FootPhase::Stance, 0.05);
  ASSERT_EQ(feet[index(LegId::R2)].size(), 1u);
  EXPECT_TRUE(feet[index(LegId::L1)].empty());
  const Eigen::Vector3d in_body = LegKinematics(geometry.leg(LegId::R2)).footPosition(s.angles);
  // Turned by 90 degrees: body x points along world y, body y along world -x.
  const Eigen::Vector3d expected(1.0 - in_body.y(), 2.0 + in_body.x(), 0.2 + in_body.z());
  EXPECT_TRUE(feet[index(LegId::R2)][0].world.isApprox(expected, 1e-12));
  EXPECT_GT(feet[index(LegId::R2)][0].world.x(), 1.0);  // facing +y, the body's right is world +x

  const auto swinging = footPoints(record, geometry, FootPhase::Swing, 0.05);
  ASSERT_EQ(swinging[index(LegId::L1)].size(), 1u);
  EXPECT_TRUE(swinging[index(LegId::R2)].empty());
  EXPECT_TRUE(swinging[index(LegId::L1)][0].world.isApprox(
      Pose::fromRollPitchYaw(body.roll_pitch_yaw, body.position)
          .toWorld(LegKinematics(geometry.leg(LegId::L1)).footPosition(s.angles)),
      1e-12));
}

TEST(FootPoints, ThinsEachStancePhaseButKeepsItsStart) {
  const RunRecord record = testing::makeRecord(testing::tripodRun());
  const auto feet = footPoints(record, robot(), FootPhase::Stance, 0.1);
  // L1 stands 0.5..0.99, 1.5..1.99, ..., 11.5..11.99 s: 12 stance phases of 50 ticks,
  // one dot every 0.1 s = 5 dots each.
  EXPECT_EQ(feet[index(LegId::L1)].size(), 12u * 5u);
  EXPECT_NEAR(feet[index(LegId::L1)][0].time_s, 0.5, 1e-9);
  EXPECT_NEAR(feet[index(LegId::L1)][5].time_s, 1.5, 1e-9);
}

TEST(GaitDiagram, OneBlackBarPerSwingInTheWindowAndRowsFromL1ToR3) {
  const RunRecord record = testing::makeRecord(testing::tripodRun());
  GaitDiagramOptions options;
  options.window_s = 4.0;
  const std::string svg = gaitDiagramSvg(buildGaitTimeline(record), options);
  // 8..12 s: four swings per leg, plus the legend's black box.
  EXPECT_EQ(count(svg, "fill=\"black\"/>"), 6 * 4 + 1);
  EXPECT_EQ(count(svg, "<svg"), 1);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  // Rows top to bottom L1 L2 L3 R1 R2 R3.
  double last_y = -1.0;
  for (LegId leg : kAllLegs) {
    const std::regex label("<text x=\"[0-9.]+\" y=\"([0-9.]+)\"[^>]*>" + std::string(name(leg)) + "</text>");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(svg, m, label)) << name(leg);
    const double y = std::stod(m[1]);
    EXPECT_GT(y, last_y) << name(leg);
    last_y = y;
  }
  // L1 swings 8.0..8.5 s: the first bar starts at the left edge and is an eighth of the plot wide.
  const double plot_width = options.width_px - 50.0 - 20.0;
  EXPECT_NE(svg.find("<rect x=\"50.00\" y=\"45.00\" width=\"" + std::to_string(plot_width / 8).substr(0, 6)),
            std::string::npos)
      << svg.substr(0, 2000);
  EXPECT_EQ(svg, gaitDiagramSvg(buildGaitTimeline(record), options));  // deterministic
}

TEST(GaitDiagram, MissingLegDataIsGrey) {
  RunRecord record = testing::makeRecord(testing::tripodRun());
  record.sensors[index(LegId::R3)].clear();
  const std::string svg = gaitDiagramSvg(buildGaitTimeline(record), GaitDiagramOptions{});
  EXPECT_NE(svg.find("no data"), std::string::npos);
  const std::string complete = gaitDiagramSvg(buildGaitTimeline(testing::makeRecord(testing::tripodRun())),
                                              GaitDiagramOptions{});
  EXPECT_EQ(complete.find("no data"), std::string::npos);
}

// The first and last point of the first polyline (the top view's body path), in px.
std::pair<Eigen::Vector2d, Eigen::Vector2d> bodyPathEnds(const std::string& svg) {
  const auto start = svg.find("<polyline points=\"") + 18;
  const auto end = svg.find('"', start);
  std::stringstream points(svg.substr(start, end - start));
  std::vector<Eigen::Vector2d> p;
  std::string pair;
  while (points >> pair) {
    const auto comma = pair.find(',');
    p.emplace_back(std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1)));
  }
  return {p.front(), p.back()};
}

TEST(Trajectory, TopViewHasEqualAxisScalingAndYUp) {
  testing::SyntheticRun run = testing::tripodRun();
  run.position = [](double t) { return Eigen::Vector3d(0.2 * t, 0.1 * t, 0.2); };  // to (2.4, 1.2)
  const std::string svg = trajectorySvg(testing::makeRecord(run), robot(), TrajectoryOptions{});
  const auto [first, last] = bodyPathEnds(svg);
  const double px_per_m_x = (last.x() - first.x()) / 2.4;
  const double px_per_m_y = -(last.y() - first.y()) / 1.2;  // SVG y grows downwards
  EXPECT_GT(px_per_m_x, 100.0);
  EXPECT_NEAR(px_per_m_x, px_per_m_y, 0.02);
  EXPECT_EQ(svg.find(">fall</text>"), std::string::npos);
  for (LegId leg : kAllLegs) EXPECT_NE(svg.find(legColour(leg)), std::string::npos);
}

TEST(Trajectory, FallsAreMarked) {
  testing::SyntheticRun run = testing::tripodRun();
  run.fallen = [](double t) { return t > 6.0; };
  const std::string svg = trajectorySvg(testing::makeRecord(run), robot(), TrajectoryOptions{});
  EXPECT_EQ(count(svg, ">fall</text>"), 1);
}

TEST(FootHeight, TracesFollowTheBodyPoseAndTheKinematics) {
  testing::SyntheticRun run = testing::tripodRun();
  run.position = [](double t) { return Eigen::Vector3d(0.1 * t, 0.0, t > 6.0 && t < 6.5 ? 0.45 : 0.2); };
  const RunRecord record = testing::makeRecord(run);
  const FootHeightTraces traces = footHeightTraces(record, robot());
  const auto& l1 = traces.feet[index(LegId::L1)];
  ASSERT_EQ(l1.size(), record.sensor(LegId::L1).size());
  auto at = [&](double t) {
    for (const Eigen::Vector2d& p : l1)
      if (std::abs(p.x() - t) < 1e-6) return p.y();
    ADD_FAILURE() << "no sample at " << t;
    return 0.0;
  };
  // The same leg angles at 6.2 s and at 7.2 s (one cycle on), the body 0.25 m higher.
  EXPECT_NEAR(at(6.2) - at(7.2), 0.25, 1e-9);
  EXPECT_EQ(traces.body_underside.size(), record.body.size());
}

TEST(FootHeight, OneLinePerLegAndTheBodyUndersideDashed) {
  const std::string svg = footHeightSvg(testing::makeRecord(testing::tripodRun()), robot(), FootHeightOptions{});
  EXPECT_EQ(count(svg, "<polyline"), 7);
  EXPECT_EQ(count(svg, "stroke-dasharray"), 2);  // the underside and its legend
  for (LegId leg : kAllLegs) {
    EXPECT_NE(svg.find(">" + std::string(name(leg)) + "</text>"), std::string::npos);
    EXPECT_NE(svg.find(legColour(leg)), std::string::npos);
  }
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
}

}  // namespace
}  // namespace walknet::analysis
