// The behaviour metrics (docs/analysis.md, "Behaviour metrics") on synthetic runs whose
// answers are known by construction, and the expect: claims of the behaviour scenarios.
#include <gtest/gtest.h>

#include <cmath>

#include "synthetic_run.hpp"
#include "walknet/analysis/behaviour_metrics.hpp"
#include "walknet/analysis/expectations.hpp"
#include "walknet/analysis/run_summary.hpp"
#include "walknet/analysis/sweep_plot.hpp"
#include "walknet/config_file.hpp"
#include "walknet/kinematics/angles.hpp"
#include "walknet/kinematics/geometry.hpp"

namespace walknet::analysis {
namespace {

using testing::kTickSeconds;
using testing::makeRecord;
using testing::SyntheticRun;

// makeRecord's first body state has utime 5 s: scenario (world) times are 5 s later than
// the run's own time axis.
constexpr double kWorldOffset = 5.0;

SyntheticRun circleRun(double radius, double speed, double sign) {
  SyntheticRun run = testing::tripodRun();
  run.duration_s = 12.0;
  const double omega = speed / radius;
  run.position = [=](double t) {
    return Eigen::Vector3d(radius * std::sin(omega * t), sign * radius * (1.0 - std::cos(omega * t)), 0.2);
  };
  run.yaw = [=](double t) { return std::remainder(sign * omega * t, 2.0 * kPi); };
  return run;
}

TEST(Turning, RadiusAndDirectionOfKnownCircles) {
  const RunSummary left = summarise(makeRecord(circleRun(1.5, 0.2, +1.0)), AnalysisOptions{});
  ASSERT_TRUE(left.turning.radius_m);
  EXPECT_NEAR(*left.turning.radius_m, 1.5, 0.01);
  EXPECT_EQ(left.turning.direction, "left");
  EXPECT_NEAR(*left.turning.heading_rate_deg_per_s, 0.2 / 1.5 * 180.0 / kPi, 0.05);
  ASSERT_EQ(left.turning.heading_per_second_deg.size(), 13u);  // 0 .. 12 s
  EXPECT_NEAR(left.turning.heading_per_second_deg[6], 6.0 * 0.2 / 1.5 * 180.0 / kPi, 0.1);

  const RunSummary right = summarise(makeRecord(circleRun(0.8, 0.2, -1.0)), AnalysisOptions{});
  ASSERT_TRUE(right.turning.radius_m);
  EXPECT_NEAR(*right.turning.radius_m, 0.8, 0.01);
  EXPECT_EQ(right.turning.direction, "right");
  EXPECT_LT(*right.turning.curvature_per_m, 0.0);
}

TEST(Turning, StraightWalkHasNoRadiusAndItsDrift) {
  SyntheticRun run = testing::tripodRun();
  run.position = [](double t) { return Eigen::Vector3d(0.1 * t, 0.01 * t, 0.2); };  // drifts left
  const RunSummary s = summarise(makeRecord(run), AnalysisOptions{});
  EXPECT_EQ(s.turning.direction, "straight");
  EXPECT_FALSE(s.turning.radius_m);
  EXPECT_NEAR(s.turning.lateral_drift_m, 0.01 * (run.duration_s - 2.0), 1e-6);
  EXPECT_NEAR(s.turning.heading_change_deg, 0.0, 1e-9);
}

TEST(BodyHeight, MinMeanMaxOverTheWindowAndUprightMinimum) {
  SyntheticRun run = testing::tripodRun();
  run.fallen = [](double t) { return t >= 6.0 && t < 7.0; };
  RunRecord record = makeRecord(run);
  for (BodySample& b : record.body) {
    const double t = record.secondsSinceStart(b.utime);
    b.height = b.fallen ? 0.05 : (t < 2.0 ? 0.5 : 0.2);  // the 0.5 m start is outside the window
  }
  const RunSummary s = summarise(record, AnalysisOptions{});
  EXPECT_NEAR(*s.body_height.min_m, 0.05, 1e-12);
  EXPECT_NEAR(*s.body_height.max_m, 0.2, 1e-12);
  EXPECT_NEAR(*s.body_height.min_upright_m, 0.2, 1e-12);
  EXPECT_NEAR(*s.body_height.mean_m, (0.05 * 100 + 0.2 * 901) / 1001.0, 1e-3);
  const std::string svg = bodyHeightSvg(record, {}, HeightPlotOptions{});
  EXPECT_NE(svg.find("#f4b0b0"), std::string::npos) << "the fall is shaded";
}

// A tripod in which R2 steps `shift` of a cycle late from 5.0 s until `back_s`.
RunRecord shiftedR2(double shift, double back_s) {
  SyntheticRun run = testing::tripodRun();
  run.duration_s = 14.0;
  const auto normal = run.legs;
  run.stance = [=](LegId leg, double t) {
    testing::LegPattern p = normal[index(leg)];
    if (leg == LegId::R2 && t >= 5.0 && t < back_s) p.offset += shift;
    return testing::inStance(p, t);
  };
  return makeRecord(run);
}

AnalysisOptions blockR2() {
  AnalysisOptions o;
  o.perturbations.push_back({PerturbationKind::BlockStance, LegId::R2, kWorldOffset + 5.0, kWorldOffset + 5.5, {}});
  return o;
}

TEST(Recovery, UndisturbedLegIsNormalAtItsFirstStep) {
  const RunSummary s = summarise(shiftedR2(0.0, 0.0), blockR2());
  ASSERT_EQ(s.recoveries.size(), 1u);
  const RecoverySummary& r = s.recoveries[0];
  ASSERT_EQ(r.pairs.size(), 3u);  // R1, R3, L2
  EXPECT_EQ(r.pairs[0].reference, LegId::R1);
  EXPECT_EQ(r.pairs[2].reference, LegId::L2);
  EXPECT_NEAR(*r.pairs[2].phase_before, 0.5, 1e-6);  // tripod: R2 with L1 and L3, half a cycle from L2
  ASSERT_TRUE(r.steps_to_recover);
  EXPECT_EQ(*r.steps_to_recover, 1);
  EXPECT_NEAR(*r.recovery_time_s, 0.5, 1e-6);  // lift-off at 6.0 s, block ended at 5.5 s
}

TEST(Recovery, CountsTheAbnormalStepsUntilCoordinationIsBack) {
  // Lift-offs of R2 after the block: 6.3 (0.3 late), then 7.0 and 8.0 on time again.
  const RunSummary s = summarise(shiftedR2(0.3, 7.0), blockR2());
  const RecoverySummary& r = s.recoveries.at(0);
  ASSERT_TRUE(r.steps_to_recover) << r.note;
  EXPECT_EQ(*r.steps_to_recover, 2);
  EXPECT_NEAR(*r.recovery_time_s, 1.5, 1e-6);
  ASSERT_GE(r.steps_after.size(), 3u);
  EXPECT_FALSE(r.steps_after[0].normal);
  EXPECT_TRUE(r.steps_after[1].normal);
}

TEST(Recovery, NeverRecoveringIsNullWithAReason) {
  const RunSummary s = summarise(shiftedR2(0.3, 100.0), blockR2());
  const RecoverySummary& r = s.recoveries.at(0);
  EXPECT_FALSE(r.steps_to_recover);
  EXPECT_FALSE(r.recovery_time_s);
  EXPECT_NE(r.note.find("did not come back"), std::string::npos) << r.note;
  EXPECT_TRUE(toJson(s)["recovery"][0]["steps_to_recover"].is_null());
}

TEST(Recovery, TooLittleWalkingBeforeThePerturbationIsSaid) {
  AnalysisOptions o;
  o.perturbations.push_back({PerturbationKind::BlockStance, LegId::R2, kWorldOffset + 2.5, kWorldOffset + 3.0, {}});
  const RunSummary s = summarise(shiftedR2(0.0, 0.0), o);
  EXPECT_FALSE(s.recoveries.at(0).steps_to_recover);
  EXPECT_NE(s.recoveries.at(0).note.find("too few steps"), std::string::npos);
}

// Standing, pulled back at 5 cm/s from 1.0 to 1.5 s, then going on backwards at `after` m/s for 1 s.
RunRecord pulledRecord(double after) {
  SyntheticRun run = testing::tripodRun();
  run.duration_s = 5.0;
  run.position = [=](double t) {
    double x = -0.05 * std::clamp(t - 1.0, 0.0, 0.5);
    x += after * std::clamp(t - 1.5, 0.0, 1.0);
    return Eigen::Vector3d(x, 0.0, 0.2);
  };
  RunRecord record = makeRecord(run);
  for (std::size_t i = 1; i < record.body.size(); ++i)
    record.body[i].forward_speed = (record.body[i].position.x() - record.body[i - 1].position.x()) / kTickSeconds;
  return record;
}

TEST(Pull, StandingStillAfterThePullIsNoBackwardWalking) {
  AnalysisOptions o;
  o.perturbations.push_back({PerturbationKind::Pull, LegId::L1, kWorldOffset + 1.0, kWorldOffset + 1.5, {-0.05, 0, 0}});
  const RunSummary still = summarise(pulledRecord(0.0), o);
  ASSERT_EQ(still.pulls.size(), 1u);
  EXPECT_NEAR(still.pulls[0].displacement_during_m, -0.025, 1e-3);
  EXPECT_NEAR(*still.pulls[0].min_forward_speed_during_mps, -0.05, 1e-6);
  EXPECT_NEAR(still.pulls[0].backward_after_m, 0.0, 1e-9);

  const RunSummary backwards = summarise(pulledRecord(-0.02), o);
  EXPECT_NEAR(backwards.pulls[0].backward_after_m, 0.02, 1e-6);
  EXPECT_NEAR(*backwards.pulls[0].min_forward_speed_after_mps, -0.02, 1e-6);
}

TEST(Start, TimeFromWalkingOnToMovingForward) {
  SyntheticRun run = testing::tripodRun();
  run.position = [](double t) { return Eigen::Vector3d(0.1 * std::max(0.0, t - 4.5), 0.0, 0.2); };
  RunRecord record = makeRecord(run);
  record.supervisor = {{1000, false, 0.2, 0.0}, {1400, true, 0.2, 0.0}};  // walking_on at 4.0 s
  const RunSummary s = summarise(record, AnalysisOptions{});
  ASSERT_TRUE(s.start.walking_on_s);
  EXPECT_NEAR(*s.start.walking_on_s, 4.0, 1e-9);
  EXPECT_TRUE(s.start.started_from_standing);
  ASSERT_TRUE(s.start.time_to_walk_s);
  EXPECT_NEAR(*s.start.time_to_walk_s, 0.5 + kStartDistanceM / 0.1, kTickSeconds + 1e-9);
  EXPECT_NEAR(s.start.displacement_before_m, 0.0, 1e-12);
}

TEST(StandUp, DistanceAndStepsAfterTheLastFall) {
  SyntheticRun run = testing::tripodRun();
  run.fallen = [](double t) { return t >= 5.0 && t < 7.0; };
  const RunSummary s = summarise(makeRecord(run), AnalysisOptions{});
  ASSERT_TRUE(s.stand_up.last_stand_up_s);
  EXPECT_NEAR(*s.stand_up.last_stand_up_s, 7.0, 1e-9);
  EXPECT_FALSE(s.stand_up.fallen_at_end);
  EXPECT_NEAR(*s.stand_up.distance_after_stand_up_m, 0.1 * (run.duration_s - 7.0), 1e-9);
  // From 7.0 s to the end at 12.0 s: L2, R1, R3 touch down at 7, 8, ..., 12 s, L1, R2, L3
  // at 7.5, ..., 11.5 s.
  EXPECT_EQ(s.stand_up.steps_after_stand_up, 3 * 6 + 3 * 5);

  SyntheticRun lying = testing::tripodRun();
  lying.fallen = [](double t) { return t >= 5.0; };
  const RunSummary l = summarise(makeRecord(lying), AnalysisOptions{});
  EXPECT_TRUE(l.stand_up.fallen_at_end);
  EXPECT_FALSE(l.stand_up.last_stand_up_s);
}

// The tripod run, and the same run with the body 0.25 m higher from 6.0 to 6.5 s, when
// L1, R2 and L3 swing (they stand x.5-x.99 s) and the other three stand.
struct RaisedForHalfASecond {
  SyntheticRun run = testing::tripodRun();
  RunSummary flat, raised;
  RaisedForHalfASecond() {
    AnalysisOptions o;
    o.robot = loadRobotGeometry(WALKNET_SOURCE_DIR "/config/robots/stick_insect.yaml");
    flat = summarise(makeRecord(run), o);
    run.position = [](double t) { return Eigen::Vector3d(0.1 * t, 0.0, t > 6.0 && t < 6.5 ? 0.45 : 0.2); };
    raised = summarise(makeRecord(run), o);
  }
};

TEST(FootHeights, AStanceFootOnTopOfABlockIsThatMuchHigher) {
  const RaisedForHalfASecond r;
  const RunSummary& flat = r.flat;
  const RunSummary& raised = r.raised;
  ASSERT_TRUE(flat.feet && raised.feet);
  EXPECT_NEAR(*raised.feet->max_m - *flat.feet->max_m, 0.25, 1e-9);
  EXPECT_TRUE(toJson(summarise(makeRecord(r.run), AnalysisOptions{}))["stance_foot_height"].is_null());
}

TEST(FootHeights, ASwingFootIsMeasuredOffTheGround) {
  const RaisedForHalfASecond r;
  const RunSummary& flat = r.flat;
  const RunSummary& raised = r.raised;
  ASSERT_TRUE(flat.feet && raised.feet);
  const auto l1 = std::size_t(index(LegId::L1)), r1 = std::size_t(index(LegId::R1));
  EXPECT_NEAR(*raised.feet->max_swing_height_m[l1] - *flat.feet->max_swing_height_m[l1], 0.25, 1e-9);
  EXPECT_NEAR(*raised.feet->max_swing_height_m[r1], *flat.feet->max_swing_height_m[r1], 1e-9);
  const auto json = toJson(raised);
  EXPECT_NEAR(json["swing_foot_height"]["max_by_leg_m"]["L1"].get<double>(), *raised.feet->max_swing_height_m[l1], 1e-6);
}

TEST(LegMeans, AreTheMeansOverTheLegs) {
  const RunSummary s = summarise(makeRecord(testing::tetrapodRun()), AnalysisOptions{});
  EXPECT_NEAR(*s.leg_means.step_period_s, 1.5, 0.011);
  EXPECT_NEAR(*s.leg_means.stance_duration_s, 1.0, 0.011);
  EXPECT_NEAR(*s.leg_means.swing_duration_s, 0.5, 0.011);
  EXPECT_NEAR(*s.leg_means.duty_factor, 2.0 / 3.0, 0.01);
}

TEST(PhaseDistance, IsOnTheCircle) {
  EXPECT_NEAR(phaseDistance(0.95, 0.05), 0.1, 1e-12);
  EXPECT_NEAR(phaseDistance(0.2, 0.7), 0.5, 1e-12);
  EXPECT_NEAR(phaseDistance(0.3, 0.3), 0.0, 1e-12);
}

// --- expect: claims ------------------------------------------------------------------------
const nlohmann::json kSummary = nlohmann::json::parse(R"({
  "fell": false, "gait": "tetrapod", "mean_speed_mps": 0.18, "radius": null,
  "legs": {"L1": {"steps": 7}}, "recovery": [{"steps_to_recover": 2}]})");

std::vector<ClaimResult> claims(const std::string& yaml) {
  return checkExpectations(ConfigNode::parse(yaml, "s.yaml")["expect"], kSummary);
}

TEST(Expectations, EqualRangeAndOneOf) {
  const auto r = claims(
      "expect:\n  fell: false\n  mean_speed_mps: {min: 0.15, max: 0.25}\n  gait: {one_of: [wave, tetrapod]}\n"
      "  legs.L1.steps: {min: 6}\n  recovery.0.steps_to_recover: {max: 2}\n");
  ASSERT_EQ(r.size(), 5u);
  for (const ClaimResult& c : r) EXPECT_TRUE(c.passed) << c.field << " " << c.claim << " " << c.measured;
  EXPECT_EQ(r[1].claim, ">= 0.15 and <= 0.25");
}

TEST(Expectations, FailuresMissingFieldsAndNulls) {
  const auto r = claims(
      "expect:\n  fell: true\n  mean_speed_mps: {min: 0.2}\n  gait: tripod\n  radius: {max: 1}\n"
      "  turning.radius_m: {max: 1}\n  recovery.3.steps_to_recover: 1\n");
  ASSERT_EQ(r.size(), 6u);
  for (const ClaimResult& c : r) EXPECT_FALSE(c.passed) << c.field;
  EXPECT_EQ(r[3].measured, "null");
  EXPECT_EQ(r[4].measured, "missing");
  EXPECT_NE(describeClaims(r).find("FAIL  gait == \"tripod\"  (measured \"tetrapod\")"), std::string::npos)
      << describeClaims(r);
}

TEST(Expectations, AMisspeltBoundIsAnErrorNamingFileAndField) {
  try {
    claims("expect:\n  mean_speed_mps: {minimum: 0.2}\n");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml: expect.mean_speed_mps.minimum: unknown field"), std::string::npos)
        << e.what();
  }
}

TEST(SweepPlot, OnePolylinePerSeriesWithItsPoints) {
  const std::string svg = xyPlotSvg({{"stance", {{0.1, 2.0}, {0.2, 1.0}, {0.4, 0.5}}}, {"swing", {{0.1, 0.3}, {0.4, 0.3}}}},
                                    XyPlotOptions{"t", "v", "s", 640, 400, true});
  std::size_t polylines = 0;
  for (std::size_t at = svg.find("<polyline"); at != std::string::npos; at = svg.find("<polyline", at + 1)) ++polylines;
  EXPECT_EQ(polylines, 2u);
  EXPECT_NE(svg.find(">stance<"), std::string::npos);
}

}  // namespace
}  // namespace walknet::analysis
