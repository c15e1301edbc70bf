#include "walknet/analysis/plots.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "svg_writer.hpp"
#include "walknet/kinematics/body_fit.hpp"
#include "walknet/kinematics/leg_kinematics.hpp"

namespace walknet::analysis {
namespace {

Pose bodyPose(const BodySample& b) { return Pose::fromRollPitchYaw(b.roll_pitch_yaw, b.position); }

// Index of the body sample of `tick`, or -1.
long bodyIndexOf(const RunRecord& record, std::int64_t tick) {
  const auto it = std::lower_bound(record.body.begin(), record.body.end(), tick,
                                   [](const BodySample& b, std::int64_t t) { return b.tick < t; });
  return (it != record.body.end() && it->tick == tick) ? long(it - record.body.begin()) : -1;
}

}  // namespace

const char* legColour(LegId leg) {
  // Left legs in warm, right legs in cool colours; front to hind from dark to light.
  static constexpr const char* colours[kLegCount] = {"#b2182b", "#ef8a62", "#d6a000",
                                                     "#2166ac", "#67a9cf", "#1b9e77"};
  return colours[index(leg)];
}

std::string gaitDiagramSvg(const GaitTimeline& timeline, const GaitDiagramOptions& options) {
  const double left = 50.0, right = 20.0, top = 40.0, row = 26.0, bar = 16.0, side_gap = 12.0;
  const double plot_width = options.width_px - left - right;
  const double rows_height = kLegCount * row + side_gap;
  const double height = top + rows_height + 80.0;
  SvgWriter svg(options.width_px, height);

  const double t_end = timeline.size() ? timeline.time_s.back() : 0.0;
  const double t_start = std::max(timeline.size() ? timeline.time_s.front() : 0.0, t_end - options.window_s);
  const double span = std::max(t_end - t_start, 1e-6);
  auto x_of = [&](double t) { return left + plot_width * (t - t_start) / span; };
  auto row_top = [&](LegId leg) { return top + index(leg) * row + (side(leg) == Side::Right ? side_gap : 0.0); };

  svg.text(left, 22, "Gait diagram, " + tickLabel(t_start, 0.01) + " to " + tickLabel(t_end, 0.01) +
                         " s (black bars: swing, after Cruse et al. 1998, Fig. 1)", "font-size=\"14\"");

  // Time grid and axis first, so that the bars are drawn over them.
  const double step = niceStep(span, 10);
  const double axis_y = top + rows_height + 4.0;
  svg.line(left, axis_y, left + plot_width, axis_y, "stroke=\"black\"");
  for (double t = std::ceil(t_start / step - 1e-9) * step; t <= t_end + 1e-9; t += step) {
    const double x = x_of(t);
    svg.line(x, top - 4, x, axis_y, "stroke=\"#dddddd\"");
    svg.line(x, axis_y, x, axis_y + 5, "stroke=\"black\"");
    svg.text(x, axis_y + 18, tickLabel(t, step), "text-anchor=\"middle\"");
  }
  svg.text(left + plot_width / 2, axis_y + 34, "time [s]", "text-anchor=\"middle\"");

  bool any_unknown = false;
  for (LegId leg : kAllLegs) {
    const double y = row_top(leg);
    const double mid = y + row / 2.0;
    svg.text(left - 10, mid + 4, std::string(name(leg)), "text-anchor=\"end\" font-weight=\"bold\"");
    svg.line(left, mid, left + plot_width, mid, "stroke=\"#888888\" stroke-width=\"0.5\"");
    const auto& contact = timeline.contact[index(leg)];
    // Runs of equal state; sample i stands for [t_i, t_(i+1)).
    std::size_t i = 0;
    while (i < timeline.size()) {
      std::size_t j = i;
      while (j + 1 < timeline.size() && contact[j + 1] == contact[i]) ++j;
      const double run_start = std::max(timeline.time_s[i], t_start);
      const double run_end = j + 1 < timeline.size() ? timeline.time_s[j + 1] : t_end;
      if (run_end > run_start && contact[i] != Contact::Stance) {
        const bool unknown = contact[i] == Contact::Unknown;
        any_unknown = any_unknown || unknown;
        svg.rect(x_of(run_start), mid - bar / 2, std::max(x_of(run_end) - x_of(run_start), 0.5), bar,
                 unknown ? "fill=\"#cccccc\"" : "fill=\"black\"");
      }
      i = j + 1;
    }
  }

  // Legend.
  const double legend_y = axis_y + 48;
  svg.rect(left, legend_y, 24, 10, "fill=\"black\"");
  svg.text(left + 30, legend_y + 9, "swing (foot off the ground)");
  svg.rect(left + 210, legend_y, 24, 10, "fill=\"white\" stroke=\"black\"");
  svg.text(left + 240, legend_y + 9, "stance (foot on the ground)");
  if (any_unknown) {
    svg.rect(left + 420, legend_y, 24, 10, "fill=\"#cccccc\"");
    svg.text(left + 450, legend_y + 9, "no data");
  }
  return svg.finish();
}

std::array<std::vector<FootPoint>, kLegCount> footPoints(const RunRecord& record, const RobotGeometry& robot,
                                                         FootPhase phase, double min_interval_s) {
  std::array<std::vector<FootPoint>, kLegCount> points;
  for (LegId leg : kAllLegs) {
    const LegKinematics kinematics(robot.leg(leg));
    bool in_phase = false;
    double last_kept = 0.0;
    for (const LegSensorSample& s : record.sensor(leg)) {
      if (s.ground_contact != (phase == FootPhase::Stance)) {
        in_phase = false;
        continue;
      }
      const long b = bodyIndexOf(record, s.tick);
      if (b < 0) continue;  // no body pose for this tick
      const double t = record.secondsSinceStart(s.utime);
      if (in_phase && t - last_kept < min_interval_s - 1e-9) continue;  // 1e-9: ticks in float seconds
      in_phase = true;
      last_kept = t;
      points[index(leg)].push_back({t, bodyPose(record.body[std::size_t(b)]).toWorld(kinematics.footPosition(s.angles))});
    }
  }
  return points;
}

std::string trajectorySvg(const RunRecord& record, const RobotGeometry& robot, const TrajectoryOptions& options) {
  const auto feet = footPoints(record, robot, FootPhase::Stance, options.foot_interval_s);

  // Bounds of everything drawn, in metres.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  auto include = [&](const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const BodySample& b : record.body) include(b.position);
  for (const auto& leg : feet)
    for (const FootPoint& f : leg) include(f.world);
  if (record.body.empty()) include(Eigen::Vector3d::Zero());
  const double reach = 0.5 * std::max(robot.body.length, 0.2);
  lo -= Eigen::Vector3d(reach, reach, 0.0);
  hi += Eigen::Vector3d(reach, reach, 0.0);
  lo.z() = std::min(lo.z(), 0.0) - 0.05;
  hi.z() = std::max(hi.z(), 0.0) + 0.05;

  const double left = 60.0, right = 20.0, top = 40.0, gap = 70.0;
  const double plot_width = options.width_px - left - right;
  const double scale = plot_width / (hi.x() - lo.x());  // px per metre, the same on every axis
  const double top_height = (hi.y() - lo.y()) * scale;
  const double side_top = top + top_height + gap;
  const double side_height = (hi.z() - lo.z()) * scale;
  const double height = side_top + side_height + 90.0;
  SvgWriter svg(options.width_px, height);
  auto px = [&](double x) { return left + (x - lo.x()) * scale; };
  auto py = [&](double y) { return top + (hi.y() - y) * scale; };          // top view: y up
  auto pz = [&](double z) { return side_top + (hi.z() - z) * scale; };     // side view: z up

  svg.text(left, 22, "Top view of body and stance feet, side view below (after Cruse et al. 1998, Fig. 6)",
           "font-size=\"14\"");

  // Metre grid on both views.
  const double step = niceStep(hi.x() - lo.x(), 12);
  for (double x = std::ceil(lo.x() / step) * step; x <= hi.x() + 1e-9; x += step) {
    svg.line(px(x), top, px(x), top + top_height, "stroke=\"#e0e0e0\"");
    svg.line(px(x), side_top, px(x), side_top + side_height, "stroke=\"#e0e0e0\"");
    svg.text(px(x), side_top + side_height + 16, tickLabel(x, step), "text-anchor=\"middle\"");
  }
  for (double y = std::ceil(lo.y() / step) * step; y <= hi.y() + 1e-9; y += step) {
    svg.line(left, py(y), left + plot_width, py(y), "stroke=\"#e0e0e0\"");
    svg.text(left - 6, py(y) + 4, tickLabel(y, step), "text-anchor=\"end\"");
  }
  for (double z = std::ceil(lo.z() / step) * step; z <= hi.z() + 1e-9; z += step)
    svg.text(left - 6, pz(z) + 4, tickLabel(z, step), "text-anchor=\"end\"");
  svg.rect(left, top, plot_width, top_height, "fill=\"none\" stroke=\"black\"");
  svg.rect(left, side_top, plot_width, side_height, "fill=\"none\" stroke=\"black\"");
  svg.text(left + plot_width / 2, side_top + side_height + 34, "x [m]", "text-anchor=\"middle\"");
  auto vertical_label = [&](double y, const std::string& text) {
    svg.text(16, y, text, "text-anchor=\"middle\" transform=\"rotate(-90 16 " + svgNumber(y) + ")\"");
  };
  vertical_label(top + top_height / 2, "y [m]");
  vertical_label(side_top + side_height / 2, "z [m]");
  svg.line(left, pz(0.0), left + plot_width, pz(0.0), "stroke=\"#8c6d46\" stroke-width=\"2\"");

  // Body outlines now and then: a rectangle spanning the leg insertions' length.
  double x_front = -std::numeric_limits<double>::infinity(), x_back = -x_front;
  for (const LegGeometry& g : robot.legs) {
    x_front = std::max(x_front, g.insertion.x());
    x_back = std::min(x_back, g.insertion.x());
  }
  const double centre_x = 0.5 * (x_front + x_back), half_l = 0.5 * robot.body.length, half_w = 0.5 * robot.body.width;
  const double outline_spacing = options.outline_spacing_body_lengths * robot.body.length;
  const BodySample* last_outline = nullptr;
  for (const BodySample& b : record.body) {
    const bool far_enough =
        !last_outline || (b.position.head<2>() - last_outline->position.head<2>()).norm() >= outline_spacing;
    if (!far_enough && &b != &record.body.back()) continue;
    last_outline = &b;
    const Pose pose = bodyPose(b);
    std::vector<Eigen::Vector2d> corners;
    for (const auto& c : {Eigen::Vector2d(half_l, half_w), Eigen::Vector2d(half_l, -half_w),
                          Eigen::Vector2d(-half_l, -half_w), Eigen::Vector2d(-half_l, half_w)}) {
      const Eigen::Vector3d w = pose.toWorld(Eigen::Vector3d(centre_x + c.x(), c.y(), 0.0));
      corners.emplace_back(px(w.x()), py(w.y()));
    }
    svg.path(corners, true, "fill=\"none\" stroke=\"#999999\" stroke-width=\"0.8\"");
  }

  // Stance feet, one colour per leg, on both views.
  for (LegId leg : kAllLegs) {
    const std::string style = std::string("fill=\"") + legColour(leg) + "\"";
    for (const FootPoint& f : feet[index(leg)]) {
      svg.circle(px(f.world.x()), py(f.world.y()), 1.8, style);
      svg.circle(px(f.world.x()), pz(f.world.z()), 1.4, style);
    }
  }

  // The body's centre path (every tick, thinned to about 4000 points).
  const std::size_t stride = std::max<std::size_t>(1, record.body.size() / 4000);
  std::vector<Eigen::Vector2d> top_path, side_path;
  for (std::size_t i = 0; i < record.body.size(); i += stride) {
    const Eigen::Vector3d& p = record.body[i].position;
    top_path.emplace_back(px(p.x()), py(p.y()));
    side_path.emplace_back(px(p.x()), pz(p.z()));
  }
  if (!record.body.empty()) {
    const Eigen::Vector3d& p = record.body.back().position;
    top_path.emplace_back(px(p.x()), py(p.y()));
    side_path.emplace_back(px(p.x()), pz(p.z()));
    const Eigen::Vector3d& s = record.body.front().position;
    svg.circle(px(s.x()), py(s.y()), 4, "fill=\"none\" stroke=\"black\" stroke-width=\"1.5\"");
    svg.text(px(s.x()) + 6, py(s.y()) - 6, "start");
  }
  svg.path(top_path, false, "fill=\"none\" stroke=\"black\" stroke-width=\"1.5\"");
  svg.path(side_path, false, "fill=\"none\" stroke=\"black\" stroke-width=\"1.5\"");

  // Falls: a red cross where the body went down.
  bool was_fallen = false;
  for (const BodySample& b : record.body) {
    if (b.fallen && !was_fallen) {
      const double x = px(b.position.x()), y = py(b.position.y());
      svg.line(x - 6, y - 6, x + 6, y + 6, "stroke=\"red\" stroke-width=\"2\"");
      svg.line(x - 6, y + 6, x + 6, y - 6, "stroke=\"red\" stroke-width=\"2\"");
      svg.text(x + 8, y + 14, "fall", "fill=\"red\"");
    }
    was_fallen = b.fallen;
  }

  // Legend.
  const double legend_y = side_top + side_height + 56;
  double x = left;
  for (LegId leg : kAllLegs) {
    svg.circle(x + 5, legend_y - 4, 4, std::string("fill=\"") + legColour(leg) + "\"");
    svg.text(x + 13, legend_y, std::string(name(leg)) + " foot in stance");
    x += 120;
  }
  svg.line(x, legend_y - 4, x + 24, legend_y - 4, "stroke=\"black\" stroke-width=\"1.5\"");
  svg.text(x + 30, legend_y, "body centre");
  return svg.finish();
}

FootHeightTraces footHeightTraces(const RunRecord& record, const RobotGeometry& robot) {
  FootHeightTraces traces;
  const auto stance = footPoints(record, robot, FootPhase::Stance, 0.0);
  const auto swing = footPoints(record, robot, FootPhase::Swing, 0.0);
  for (LegId leg : kAllLegs) {
    auto& trace = traces.feet[index(leg)];
    for (const auto* phase : {&stance, &swing})
      for (const FootPoint& p : (*phase)[index(leg)]) trace.emplace_back(p.time_s, p.world.z());
    std::sort(trace.begin(), trace.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() < b.x(); });
  }
  for (const BodySample& b : record.body)
    traces.body_underside.emplace_back(record.secondsSinceStart(b.utime), b.position.z() - robot.body.rest_height);
  return traces;
}

std::string footHeightSvg(const RunRecord& record, const RobotGeometry& robot, const FootHeightOptions& options) {
  const double left = 60.0, right = 90.0, top = 30.0, bottom = 40.0;
  const double plot_w = options.width_px - left - right, plot_h = options.height_px - top - bottom;
  const double t_end = record.body.empty() ? 1.0 : std::max(record.secondsSinceStart(record.body.back().utime), 1e-3);
  const FootHeightTraces traces = footHeightTraces(record, robot);
  const auto& feet = traces.feet;
  const auto& underside = traces.body_underside;
  double z_max = 0.05;
  for (const auto& leg : feet)
    for (const Eigen::Vector2d& p : leg) z_max = std::max(z_max, p.y());
  for (const Eigen::Vector2d& p : underside) z_max = std::max(z_max, p.y());
  const TimePlot plot{left, top, plot_w, plot_h, t_end, z_max * 1.1};

  SvgWriter svg(options.width_px, options.height_px);
  plot.grid(svg);
  const auto plotted = [&](const std::vector<Eigen::Vector2d>& points) {
    std::vector<Eigen::Vector2d> out;
    out.reserve(points.size());
    for (const Eigen::Vector2d& p : points) out.emplace_back(plot.x(p.x()), plot.y(p.y()));
    return out;
  };
  svg.path(plotted(underside), false, "fill=\"none\" stroke=\"#777777\" stroke-dasharray=\"6 4\"");
  for (LegId leg : kAllLegs) {
    svg.path(plotted(feet[index(leg)]), false,
             "fill=\"none\" stroke=\"" + std::string(legColour(leg)) + "\" stroke-width=\"1.2\"");
    const double y = top + 14.0 * (index(leg) + 1);
    svg.line(left + plot_w + 10.0, y - 4.0, left + plot_w + 30.0, y - 4.0,
             "stroke=\"" + std::string(legColour(leg)) + "\" stroke-width=\"2\"");
    svg.text(left + plot_w + 35.0, y, std::string(name(leg)));
  }
  svg.line(left + plot_w + 10.0, top + 14.0 * 7 - 4.0, left + plot_w + 30.0, top + 14.0 * 7 - 4.0,
           "stroke=\"#777777\" stroke-dasharray=\"6 4\"");
  svg.text(left + plot_w + 35.0, top + 14.0 * 7, "body");
  svg.rect(left, top, plot_w, plot_h, "fill=\"none\" stroke=\"black\"");
  svg.text(left, 18.0, "foot height above the ground [m]; dashed: the underside of the body");
  svg.text(left + plot_w, top + plot_h + 32.0, "time [s]", "text-anchor=\"end\"");
  return svg.finish();
}

}  // namespace walknet::analysis
