// The analyser's metrics on synthetic runs whose answers are known by construction:
// tripod, tetrapod and wave patterns, a random pattern, falls, a known trajectory,
// republished ticks, the fallback to controller states, and the JSON fields.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "synthetic_run.hpp"
#include "walknet/analysis/run_summary.hpp"
#include "walknet/kinematics/angles.hpp"

namespace walknet::analysis {
namespace {

using testing::kTickSeconds;
using testing::makeRecord;
using testing::SyntheticRun;


const PhaseEstimate& ipsi(const RunSummary& s, std::size_t i) { return s.coordination.evidence.ipsilateral[i]; }
const PhaseEstimate& contra(const RunSummary& s, std::size_t i) { return s.coordination.evidence.contralateral[i]; }

TEST(RunSummary, PerfectTripodIsTripod) {
  const RunSummary s = summarise(makeRecord(testing::tripodRun()), AnalysisOptions{});
  EXPECT_EQ(s.coordination.gait.gait, "tripod");
  for (std::size_t i = 0; i < kIpsilateralPairs.size(); ++i) {
    ASSERT_TRUE(ipsi(s, i).phase) << pairName(kIpsilateralPairs[i]);
    EXPECT_NEAR(*ipsi(s, i).phase, 0.5, 0.02) << pairName(kIpsilateralPairs[i]);
    EXPECT_GT(ipsi(s, i).consistency, 0.99);
  }
  for (std::size_t i = 0; i < kContralateralPairs.size(); ++i) {
    ASSERT_TRUE(contra(s, i).phase);
    EXPECT_NEAR(*contra(s, i).phase, 0.5, 0.02) << pairName(kContralateralPairs[i]);
  }
  for (const LegSummary& leg : s.legs) {
    // 10 s window, period 1 s: 9 or 10 complete swings depending on where the window cuts.
    EXPECT_GE(leg.steps, 9) << name(leg.leg);
    EXPECT_LE(leg.steps, 10) << name(leg.leg);
    ASSERT_TRUE(leg.duty_factor);
    EXPECT_NEAR(*leg.duty_factor, 0.5, 0.02);
    EXPECT_NEAR(*leg.step_period_s, 1.0, 1e-6);
    EXPECT_NEAR(*leg.swing_duration_s, 0.5, 0.011);
    EXPECT_NEAR(*leg.stance_duration_s, 0.5, 0.011);
    EXPECT_EQ(leg.stance_source, StanceSource::GroundContact);
  }
  EXPECT_EQ(*s.support.min_legs_in_stance, 3);
  EXPECT_LT(s.support.fraction_time_ge4_stance, 0.1);
  EXPECT_FALSE(s.coordination.back_to_front_left);  // 0.5 is no wave direction
}

TEST(RunSummary, PerfectBackToFrontTetrapodIsTetrapod) {
  const RunSummary s = summarise(makeRecord(testing::tetrapodRun()), AnalysisOptions{});
  EXPECT_EQ(s.coordination.gait.gait, "tetrapod");
  for (std::size_t i = 0; i < kIpsilateralPairs.size(); ++i) {
    ASSERT_TRUE(ipsi(s, i).phase);
    EXPECT_NEAR(*ipsi(s, i).phase, 1.0 / 3.0, 0.02) << pairName(kIpsilateralPairs[i]);
  }
  for (std::size_t i = 0; i < kContralateralPairs.size(); ++i) EXPECT_NEAR(*contra(s, i).phase, 0.5, 0.02);
  for (const LegSummary& leg : s.legs) {
    EXPECT_NEAR(*leg.duty_factor, 2.0 / 3.0, 0.02) << name(leg.leg);
    EXPECT_NEAR(*leg.step_period_s, 1.5, 1e-6);
  }
  EXPECT_EQ(*s.support.min_legs_in_stance, 4);
  EXPECT_DOUBLE_EQ(s.support.fraction_time_ge4_stance, 1.0);
  EXPECT_TRUE(s.coordination.back_to_front_left);
  EXPECT_TRUE(s.coordination.back_to_front_right);
  EXPECT_TRUE(s.coordination.gait.criteria[1].met);
  EXPECT_FALSE(s.coordination.gait.criteria[0].met);  // never 5 legs down: not a wave gait
}

TEST(RunSummary, TetrapodWithJitteredStepsIsStillTetrapod) {
  // The perfect tetrapod's lift-offs and touch-downs moved by up to +-40 ms each, as a
  // real controller's would be.
  const SyntheticRun perfect = testing::tetrapodRun();
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.04, 0.04);
  std::array<std::vector<double>, kLegCount> switches;  // lift-off, touch-down, lift-off, ...
  for (LegId leg : kAllLegs) {
    const testing::LegPattern& p = perfect.legs[index(leg)];
    for (double lift = (p.offset - 1.0) * p.period_s; lift < perfect.duration_s + p.period_s; lift += p.period_s) {
      switches[index(leg)].push_back(lift + jitter(random));
      switches[index(leg)].push_back(lift + (1.0 - p.duty) * p.period_s + jitter(random));
    }
  }
  SyntheticRun run = perfect;
  run.stance = [&](LegId leg, double t) {
    const auto& s = switches[index(leg)];
    return (std::upper_bound(s.begin(), s.end(), t) - s.begin()) % 2 == 0;
  };
  const RunSummary s = summarise(makeRecord(run), AnalysisOptions{});
  EXPECT_EQ(s.coordination.gait.gait, "tetrapod") << s.coordination.gait.criteria[1].why;
  EXPECT_TRUE(s.coordination.back_to_front_left);
  EXPECT_TRUE(s.coordination.back_to_front_right);
  EXPECT_LT(*s.support.min_legs_in_stance, 4);  // jitter makes brief three-leg moments
  EXPECT_GT(s.support.fraction_time_ge4_stance, 0.9);
}

TEST(RunSummary, FrontToBackWaveIsNotBackToFront) {
  SyntheticRun run = testing::tetrapodRun();
  for (LegId leg : kAllLegs) {
    const double wave = segment(leg) / 3.0;  // front first, then middle, then hind
    run.legs[index(leg)].offset = std::fmod(wave + (side(leg) == Side::Right ? 0.5 : 0.0), 1.0);
  }
  const RunSummary s = summarise(makeRecord(run), AnalysisOptions{});
  EXPECT_NEAR(*ipsi(s, 0).phase, 2.0 / 3.0, 0.02);
  EXPECT_FALSE(s.coordination.back_to_front_left);
  EXPECT_FALSE(s.coordination.back_to_front_right);
}

TEST(RunSummary, OneLegAtATimeIsWave) {
  SyntheticRun run;
  run.duration_s = 20.0;
  // Swing order L3 L2 L1 R3 R2 R1, each a sixth of the cycle: five legs always down.
  const std::array<double, kLegCount> offsets = {2 / 6.0, 1 / 6.0, 0.0, 5 / 6.0, 4 / 6.0, 3 / 6.0};
  for (LegId leg : kAllLegs) run.legs[index(leg)] = {2.4, 5.0 / 6.0, offsets[index(leg)]};
  const RunSummary s = summarise(makeRecord(run), AnalysisOptions{});
  EXPECT_EQ(s.coordination.gait.gait, "wave");
  EXPECT_EQ(*s.support.min_legs_in_stance, 5);
  EXPECT_NEAR(*s.legs[0].duty_factor, 5.0 / 6.0, 0.02);
}

TEST(RunSummary, RandomPatternIsIrregular) {
  std::mt19937 random(42);
  std::uniform_real_distribution<double> stance(0.3, 1.6), swing(0.15, 0.5);
  // Each leg alternates stance and swing with independent random durations.
  std::array<std::vector<double>, kLegCount> switches;
  for (auto& s : switches) {
    double t = -std::uniform_real_distribution<double>(0.0, 1.0)(random);
    while (t < 30.0) {
      t += stance(random);
      s.push_back(t);
      t += swing(random);
      s.push_back(t);
    }
  }
  SyntheticRun run;
  run.duration_s = 30.0;
  run.stance = [&](LegId leg, double t) {
    const auto& s = switches[index(leg)];
    return (std::upper_bound(s.begin(), s.end(), t) - s.begin()) % 2 == 0;
  };
  const RunSummary s = summarise(makeRecord(run), AnalysisOptions{});
  EXPECT_EQ(s.coordination.gait.gait, "irregular");
  for (const GaitCriterion& c : s.coordination.gait.criteria) EXPECT_FALSE(c.met) << c.gait << ": " << c.why;
  for (const LegSummary& leg : s.legs) EXPECT_GT(leg.steps, 10);
}

TEST(RunSummary, StandingStillIsNoGait) {
  SyntheticRun run;
  run.stance = [](LegId, double) { return true; };
  run.speed_mps = 0.0;
  const RunSummary s = summarise(makeRecord(run), AnalysisOptions{});
  EXPECT_EQ(s.coordination.gait.gait, "irregular");  // >= 5 legs down, but no steps at all
  EXPECT_EQ(s.coordination.evidence.min_cycles_per_leg, 0);
  for (const LegSummary& leg : s.legs) {
    EXPECT_EQ(leg.steps, 0);
    EXPECT_FALSE(leg.duty_factor);
  }
  EXPECT_FALSE(ipsi(s, 0).phase);
}

TEST(RunSummary, FallsAreCountedAndTimed) {
  SyntheticRun run = testing::tripodRun();
  run.fallen = [](double t) { return (t >= 5.0 && t < 6.0) || t >= 8.0; };
  const RunSummary s = summarise(makeRecord(run), AnalysisOptions{});
  EXPECT_TRUE(s.falls.fell);
  EXPECT_EQ(s.falls.fall_count, 2);
  ASSERT_TRUE(s.falls.first_fall_s);
  EXPECT_NEAR(*s.falls.first_fall_s, 5.0, 1e-9);

  const RunSummary upright = summarise(makeRecord(testing::tripodRun()), AnalysisOptions{});
  EXPECT_FALSE(upright.falls.fell);
  EXPECT_EQ(upright.falls.fall_count, 0);
  EXPECT_FALSE(upright.falls.first_fall_s);
}

TEST(RunSummary, DistanceSpeedAndHeadingOnAKnownCircle) {
  // One and a half turns on a circle of radius 1 m at 0.2 m/s: the heading changes by
  // 540 degrees (unwrapped through +-180), the path is 3 pi m, the net displacement 2 m.
  const double radius = 1.0, speed = 0.2, omega = speed / radius;
  const double duration = 3.0 * kPi / speed;
  SyntheticRun run = testing::tripodRun();
  run.duration_s = std::floor(duration / kTickSeconds) * kTickSeconds;
  run.position = [&](double t) {
    return Eigen::Vector3d(radius * std::sin(omega * t), radius * (1.0 - std::cos(omega * t)), 0.2);
  };
  run.yaw = [&](double t) { return std::remainder(omega * t, 2.0 * kPi); };  // as a sensor reports it
  const RunSummary s = summarise(makeRecord(run), AnalysisOptions{});
  const double end_angle = omega * run.duration_s;
  EXPECT_NEAR(s.motion.heading_change_deg, end_angle * 180.0 / kPi, 1e-6);
  EXPECT_NEAR(s.motion.heading_change_deg, 540.0, 0.2);
  EXPECT_NEAR(s.motion.path_length_m, radius * end_angle, 1e-4);
  EXPECT_NEAR(s.motion.distance_m, 2.0 * radius * std::abs(std::sin(end_angle / 2.0)), 1e-9);
  ASSERT_TRUE(s.motion.mean_speed_mps);
  EXPECT_NEAR(*s.motion.mean_speed_mps, speed, 1e-4);
  EXPECT_NEAR(*s.motion.v_ref_mps, 0.1, 1e-12);
}

TEST(RunSummary, SpeedUsesOnlyTheWindowAfterSkip) {
  SyntheticRun run = testing::tripodRun();
  // Standing for 3 s, then 0.1 m/s.
  run.position = [](double t) { return Eigen::Vector3d(t < 3.0 ? 0.0 : 0.1 * (t - 3.0), 0.0, 0.2); };
  AnalysisOptions options;
  options.skip_s = 3.0;
  const RunSummary s = summarise(makeRecord(run), options);
  EXPECT_NEAR(*s.motion.mean_speed_mps, 0.1, 1e-9);
  EXPECT_NEAR(s.motion.distance_m, 0.9, 1e-9);
  options.skip_s = 0.0;
  EXPECT_NEAR(*summarise(makeRecord(run), options).motion.mean_speed_mps, 0.9 / 12.0, 1e-9);
}

TEST(RunSummary, SpeedIsNotInflatedByTickToTickJitter) {
  // 0.2 m/s along x with 2 mm of independent jitter per axis at every tick, about what the
  // body fit to drifting feet on compliant ground does (behaviour/compliant.yaml). Summed
  // from tick to tick the jitter alone would read as ~0.25 m/s of path.
  SyntheticRun run = testing::tripodRun();
  std::mt19937 rng(3);
  std::normal_distribution<double> jitter(0.0, 0.002);
  std::vector<Eigen::Vector3d> positions;
  for (int k = 0; k <= int(std::lround(run.duration_s / kTickSeconds)); ++k)
    positions.emplace_back(0.2 * k * kTickSeconds + jitter(rng), jitter(rng), 0.2);
  run.position = [&](double t) { return positions[std::size_t(std::lround(t / kTickSeconds))]; };
  const RunSummary s = summarise(makeRecord(run), AnalysisOptions{});
  EXPECT_GT(s.motion.path_length_m, 1.5 * 0.2 * run.duration_s) << "the jitter must be large enough to matter";
  ASSERT_TRUE(s.motion.mean_speed_mps);
  EXPECT_NEAR(*s.motion.mean_speed_mps, 0.2, 0.004);
}

TEST(RunSummary, VRefIsTheMeanOverWalkingTicksOfTheWindow) {
  RunRecord record = makeRecord(testing::tripodRun());
  const std::int64_t first = record.body.front().tick;
  // Replace the commands: 0.1 m/s until 6 s, standing 6..9 s, 0.3 m/s from 9 s.
  record.supervisor = {{first, true, 0.1, 0.0}, {first + 600, false, 0.5, 0.0}, {first + 900, true, 0.3, 0.0}};
  const RunSummary s = summarise(record, AnalysisOptions{});
  // Window 2..12 s (1001 ticks): walking 2..5.99 s at 0.1 (400 ticks), 9..12 s at 0.3 (301 ticks).
  const double expected = (400 * 0.1 + 301 * 0.3) / (400 + 301);
  EXPECT_NEAR(*s.motion.v_ref_mps, expected, 1e-9);
  EXPECT_NEAR(s.motion.walking_on_fraction, 701.0 / 1001.0, 1e-9);
}

TEST(RunSummary, RepublishedTicksAreCountedOnce) {
  const SyntheticRun run = testing::tripodRun();
  const RunRecord clean = makeRecord(run);
  RunRecordBuilder b;
  // Every tick twice, the resend with a different body position: the first copy wins.
  for (int copy = 0; copy < 2; ++copy) {
    for (BodySample body : clean.body) {
      if (copy == 1) body.position.x() += 10.0;
      b.addBody(body);
    }
    for (LegId leg : kAllLegs)
      for (const LegSensorSample& s : clean.sensor(leg)) b.addSensor(leg, s);
  }
  b.addSupervisor(clean.supervisor.front());
  const RunRecord doubled = std::move(b).build();
  EXPECT_EQ(doubled.body.size(), clean.body.size());
  EXPECT_EQ(doubled.duplicate_ticks, 7 * clean.body.size());
  const nlohmann::ordered_json a = toJson(summarise(clean, AnalysisOptions{}));
  nlohmann::ordered_json d = toJson(summarise(doubled, AnalysisOptions{}));
  EXPECT_EQ(d["duplicate_ticks_dropped"], 7 * clean.body.size());
  d["duplicate_ticks_dropped"] = 0;
  EXPECT_EQ(a, d);
}

TEST(RunSummary, GapsInTheTicksAreCountedAndBridged) {
  RunRecord record = makeRecord(testing::tripodRun());
  const std::size_t before = record.body.size();
  for (long i = long(record.body.size()) - 2; i > 0; i -= 50) record.body.erase(record.body.begin() + i);
  const RunSummary s = summarise(record, AnalysisOptions{});
  EXPECT_EQ(s.missing_ticks, std::int64_t(before - record.body.size()));
  EXPECT_GT(s.missing_ticks, 20);
  ASSERT_FALSE(s.warnings.empty());
  EXPECT_NE(s.warnings.front().find("missing from the log"), std::string::npos);
  EXPECT_EQ(s.coordination.gait.gait, "tripod");
  EXPECT_EQ(summarise(makeRecord(testing::tripodRun()), AnalysisOptions{}).missing_ticks, 0);
}

TEST(RunSummary, ControllerStateIsTheFallbackWithoutSensors) {
  const RunSummary s = summarise(makeRecord(testing::tripodRun(), /*with_sensors=*/false), AnalysisOptions{});
  EXPECT_EQ(s.coordination.gait.gait, "tripod");
  for (const LegSummary& leg : s.legs) EXPECT_EQ(leg.stance_source, StanceSource::ControllerState);
}

// --stance-from controller: the gait from the controllers' state although the sensors
// report every foot on the ground (as a foot dragged through a swing does in physics).
TEST(RunSummary, TheGaitCanBeTakenFromTheControllersStateOverTheSensors) {
  const RunRecord base = makeRecord(testing::tripodRun(), /*with_sensors=*/false);
  RunRecordBuilder b;
  for (const BodySample& body : base.body) {
    b.addBody(body);
    for (LegId leg : kAllLegs) {
      LegSensorSample sensor;
      sensor.tick = body.tick;
      sensor.utime = body.utime;
      sensor.angles = JointAngles(0.0, -0.3, 0.2);
      sensor.ground_contact = true;
      b.addSensor(leg, sensor);
    }
  }
  for (LegId leg : kAllLegs)
    for (const LegCommandSample& command : base.command(leg)) b.addCommand(leg, command);
  const RunRecord dragged = std::move(b).build();
  EXPECT_NE(summarise(dragged, AnalysisOptions{}).coordination.gait.gait, "tripod") << "by contact: all feet down";
  AnalysisOptions by_state;
  by_state.stance_source = StanceSource::ControllerState;
  const RunSummary s = summarise(dragged, by_state);
  EXPECT_EQ(s.coordination.gait.gait, "tripod");
  for (const LegSummary& leg : s.legs) EXPECT_EQ(leg.stance_source, StanceSource::ControllerState);
}

TEST(RunSummary, NonFiniteSamplesAreDroppedNotPropagated) {
  RunRecordBuilder b;
  RunRecord base = makeRecord(testing::tripodRun());
  for (BodySample body : base.body) {
    if (body.tick % 100 == 7) body.position.x() = std::nan("");
    b.addBody(body);
  }
  LegSensorSample bad = base.sensor(LegId::L1)[3];
  bad.angles.y() = std::numeric_limits<double>::infinity();
  b.addSensor(LegId::L1, bad);
  const RunRecord record = std::move(b).build();
  EXPECT_EQ(record.rejected_samples, 12u + 1u);
  const std::string text = toJson(summarise(record, AnalysisOptions{})).dump();
  EXPECT_EQ(text.find("NaN"), std::string::npos);
  EXPECT_EQ(text.find("nan"), std::string::npos);
}

TEST(RunSummary, StabilityMarginIgnoresFallenAndInfiniteTicks) {
  RunRecord record = makeRecord(testing::tripodRun());
  record.body[500].stability_margin = -std::numeric_limits<double>::infinity();
  record.body[600].stability_margin = -0.5;
  record.body[600].fallen = true;
  record.body[700].stability_margin = 0.011;
  const RunSummary s = summarise(record, AnalysisOptions{});
  ASSERT_TRUE(s.support.min_stability_margin_m);
  EXPECT_DOUBLE_EQ(*s.support.min_stability_margin_m, 0.011);
}

TEST(RunSummary, SkipLongerThanTheRunWarnsAndGivesNulls) {
  AnalysisOptions options;
  options.skip_s = 100.0;
  const RunSummary s = summarise(makeRecord(testing::tripodRun()), options);
  ASSERT_FALSE(s.warnings.empty());
  EXPECT_NE(s.warnings.front().find("--skip"), std::string::npos);
  const nlohmann::ordered_json j = toJson(s);
  EXPECT_TRUE(j["mean_speed_mps"].is_null());
  EXPECT_TRUE(j["legs"]["L1"]["duty_factor"].is_null());
  EXPECT_EQ(j["gait"], "irregular");
}

TEST(RunSummary, EmptyRecordIsAClearError) {
  try {
    summarise(RunRecord{}, AnalysisOptions{});
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no body states"), std::string::npos);
  }
}

TEST(RunSummaryJson, HasEveryFieldWithItsType) {
  const nlohmann::ordered_json j = toJson(summarise(makeRecord(testing::tetrapodRun()), AnalysisOptions{}));
  for (const char* key : {"distance_m", "path_length_m", "mean_speed_mps", "v_ref_mps", "heading_change_deg",
                          "duration_s", "fraction_time_ge4_stance", "min_stability_margin_m"})
    EXPECT_TRUE(j.at(key).is_number_float()) << key;
  EXPECT_TRUE(j.at("fell").is_boolean());
  EXPECT_TRUE(j.at("fall_count").is_number_integer());
  EXPECT_TRUE(j.at("first_fall_s").is_null());
  EXPECT_TRUE(j.at("min_legs_in_stance").is_number_integer());
  EXPECT_EQ(j.at("gait"), "tetrapod");
  for (const char* leg : {"L1", "L2", "L3", "R1", "R2", "R3"}) {
    const auto& l = j.at("legs").at(leg);
    EXPECT_TRUE(l.at("steps").is_number_integer()) << leg;
    for (const char* key : {"duty_factor", "step_period_s", "stance_duration_s", "swing_duration_s"})
      EXPECT_TRUE(l.at(key).is_number_float()) << leg << " " << key;
    EXPECT_EQ(l.at("stance_source"), "ground_contact");
  }
  for (const char* pair : {"L1-L2", "L2-L3", "R1-R2", "R2-R3"}) {
    const auto& p = j.at("phase").at("ipsilateral").at(pair);
    EXPECT_TRUE(p.at("phase").is_number_float()) << pair;
    EXPECT_TRUE(p.at("phase_consistency").is_number_float()) << pair;
    EXPECT_TRUE(p.at("samples").is_number_integer()) << pair;
  }
  for (const char* pair : {"R1-L1", "R2-L2", "R3-L3"})
    EXPECT_TRUE(j.at("phase").at("contralateral").at(pair).at("phase").is_number_float()) << pair;
  EXPECT_TRUE(j.at("metachronal_back_to_front").at("left").is_boolean());
  EXPECT_TRUE(j.at("metachronal_back_to_front").at("right").is_boolean());
  const auto& decision = j.at("gait_decision");
  EXPECT_EQ(decision.at("criteria").size(), 3u);
  EXPECT_TRUE(decision.at("criteria")[1].at("why").is_string());
  EXPECT_TRUE(decision.at("thresholds").at("tripod_max_mean_duty_factor").is_number());
  EXPECT_TRUE(j.at("warnings").is_array());
}

TEST(RelativePhase, AveragesOnTheCircle) {
  LegSteps reference, leg;
  reference.lift_offs = {0.0, 1.0, 2.0, 3.0};
  leg.lift_offs = {0.95, 1.05, 2.95};  // phases 0.95, 0.05, 0.95: circular mean near 0.983
  const PhaseEstimate p = relativePhase(LegId::L1, leg, LegId::L2, reference);
  ASSERT_TRUE(p.phase);
  EXPECT_EQ(p.samples, 3);
  const double angle = std::atan2(2 * std::sin(-0.1 * kPi) + std::sin(0.1 * kPi),
                                  2 * std::cos(0.1 * kPi) + std::cos(0.1 * kPi)) / (2 * kPi);
  EXPECT_NEAR(*p.phase, angle + 1.0, 1e-12);
  EXPECT_GT(p.consistency, 0.9);
  // Lift-offs outside the reference's cycles give no sample.
  leg.lift_offs = {-0.5, 3.5};
  EXPECT_FALSE(relativePhase(LegId::L1, leg, LegId::L2, reference).phase);
}

TEST(FindSteps, CountsOnlyCompleteSwingsInsideTheWindow) {
  GaitTimeline t;
  // L1: stance, swing 1.0..1.5, stance, swing 3.0..3.5, stance until 4.0 (10 ms ticks).
  for (int k = 0; k <= 400; ++k) {
    t.ticks.push_back(k);
    t.time_s.push_back(k * 0.01);
    const double s = k * 0.01 + 1e-9;
    const bool swing = (s >= 1.0 && s < 1.5) || (s >= 3.0 && s < 3.5);
    for (auto& c : t.contact) c.push_back(swing ? Contact::Swing : Contact::Stance);
  }
  const LegSteps all = findSteps(t, LegId::L1, 0.0, 4.0);
  EXPECT_EQ(all.complete_swings, 2);
  ASSERT_EQ(all.cycles.size(), 1u);
  EXPECT_NEAR(all.cycles[0].period(), 2.0, 1e-9);
  EXPECT_NEAR(all.cycles[0].swingDuration(), 0.5, 1e-9);
  EXPECT_NEAR(all.cycles[0].dutyFactor(), 0.75, 1e-9);
  // A window starting mid-swing drops the first swing.
  EXPECT_EQ(findSteps(t, LegId::L1, 1.2, 4.0).complete_swings, 1);
}

}  // namespace
}  // namespace walknet::analysis
