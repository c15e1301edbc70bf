#include "walknet/analysis/sweep_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "svg_writer.hpp"

namespace walknet::analysis {

std::string xyPlotSvg(const std::vector<PlotSeries>& series, const XyPlotOptions& options) {
  static const char* kColours[] = {"#000000", "#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e"};
  const double left = 70.0, right = 150.0, top = 40.0, bottom = 50.0;
  const double plot_w = options.width_px - left - right, plot_h = options.height_px - top - bottom;
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
  for (const PlotSeries& s : series)
    for (const auto& [x, y] : s.points) {
      x_lo = std::min(x_lo, x);
      x_hi = std::max(x_hi, x);
      y_lo = std::min(y_lo, y);
      y_hi = std::max(y_hi, y);
    }
  if (!(x_lo <= x_hi)) x_lo = 0.0, x_hi = 1.0, y_lo = 0.0, y_hi = 1.0;
  if (options.y_from_zero) y_lo = std::min(0.0, y_lo);
  if (x_hi - x_lo < 1e-9) x_lo -= 0.5, x_hi += 0.5;
  if (y_hi - y_lo < 1e-9) y_hi = y_lo + 1.0;
  const double y_margin = 0.08 * (y_hi - y_lo);
  if (!options.y_from_zero || y_lo < 0.0) y_lo -= y_margin;
  y_hi += y_margin;
  auto px = [&](double x) { return left + plot_w * (x - x_lo) / (x_hi - x_lo); };
  auto py = [&](double y) { return top + plot_h * (1.0 - (y - y_lo) / (y_hi - y_lo)); };

  SvgWriter svg(options.width_px, options.height_px);
  const double x_step = niceStep(x_hi - x_lo, 8), y_step = niceStep(y_hi - y_lo, 6);
  for (double x = std::ceil(x_lo / x_step) * x_step; x <= x_hi + 1e-9; x += x_step) {
    svg.line(px(x), top, px(x), top + plot_h, "stroke=\"#eeeeee\"");
    svg.text(px(x), top + plot_h + 15.0, tickLabel(x, x_step), "text-anchor=\"middle\"");
  }
  for (double y = std::ceil(y_lo / y_step) * y_step; y <= y_hi + 1e-9; y += y_step) {
    svg.line(left, py(y), left + plot_w, py(y), "stroke=\"#eeeeee\"");
    svg.text(left - 5.0, py(y) + 4.0, tickLabel(y, y_step), "text-anchor=\"end\"");
  }
  for (std::size_t i = 0; i < series.size(); ++i) {
    const std::string colour = kColours[i % (sizeof kColours / sizeof *kColours)];
    std::vector<Eigen::Vector2d> line;
    for (const auto& [x, y] : series[i].points) {
      line.emplace_back(px(x), py(y));
      svg.circle(px(x), py(y), 3.5, "fill=\"" + colour + "\"");
    }
    svg.path(line, false, "fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"1.5\"");
    const double ly = top + 15.0 + 18.0 * double(i);
    svg.line(left + plot_w + 10.0, ly - 4.0, left + plot_w + 30.0, ly - 4.0, "stroke=\"" + colour + "\" stroke-width=\"2\"");
    svg.text(left + plot_w + 35.0, ly, series[i].label);
  }
  svg.rect(left, top, plot_w, plot_h, "fill=\"none\" stroke=\"black\"");
  svg.text(left, 20.0, options.title, "font-size=\"14\"");
  svg.text(left + plot_w / 2.0, options.height_px - 12.0, options.x_label, "text-anchor=\"middle\"");
  svg.text(15.0, top + plot_h / 2.0, options.y_label,
           "text-anchor=\"middle\" transform=\"rotate(-90 15 " + svgNumber(top + plot_h / 2.0) + ")\"");
  return svg.finish();
}

std::string heatMapSvg(const HeatMap& map) {
  const double left = 70.0, top = 40.0, cell_w = 64.0, cell_h = 34.0, legend = 150.0;
  const double plot_w = cell_w * map.x_cells, plot_h = cell_h * map.y_cells;
  SvgWriter svg(left + plot_w + legend, top + plot_h + 55.0);
  auto colour = [&](double rate) {
    const double f = std::clamp(rate / map.rate_full, 0.0, 1.0);
    const int gb = int(std::lround(255.0 * (1.0 - f)));
    return "rgb(255," + std::to_string(gb) + "," + std::to_string(gb) + ")";
  };
  for (int j = 0; j < map.y_cells; ++j)
    for (int i = 0; i < map.x_cells; ++i) {
      const std::size_t c = std::size_t(i + map.x_cells * j);
      const int n = c < map.trials.size() ? map.trials[c] : 0, k = c < map.hits.size() ? map.hits[c] : 0;
      const double x = left + cell_w * i, y = top + plot_h - cell_h * (j + 1);
      svg.rect(x, y, cell_w, cell_h,
               "fill=\"" + (n > 0 ? colour(double(k) / n) : std::string("#dddddd")) + "\" stroke=\"#999999\"");
      svg.text(x + cell_w / 2.0, y + cell_h / 2.0 + 4.0, n > 0 ? std::to_string(k) + "/" + std::to_string(n) : "-",
               "text-anchor=\"middle\" font-size=\"11\"");
    }
  const double x_step = (map.x_hi - map.x_lo) / map.x_cells, y_step = (map.y_hi - map.y_lo) / map.y_cells;
  for (int i = 0; i <= map.x_cells; ++i)
    svg.text(left + cell_w * i, top + plot_h + 15.0, tickLabel(map.x_lo + x_step * i, x_step / 2.0),
             "text-anchor=\"middle\"");
  for (int j = 0; j <= map.y_cells; ++j)
    svg.text(left - 5.0, top + plot_h - cell_h * j + 4.0, tickLabel(map.y_lo + y_step * j, y_step / 2.0),
             "text-anchor=\"end\"");
  svg.text(left, 20.0, map.title, "font-size=\"14\"");
  svg.text(left + plot_w / 2.0, top + plot_h + 40.0, map.x_label, "text-anchor=\"middle\"");
  svg.text(15.0, top + plot_h / 2.0, map.y_label,
           "text-anchor=\"middle\" transform=\"rotate(-90 15 " + svgNumber(top + plot_h / 2.0) + ")\"");
  const double lx = left + plot_w + 20.0;
  for (int s = 0; s <= 4; ++s) {
    const double rate = map.rate_full * s / 4.0;
    svg.rect(lx, top + 22.0 * s, 18.0, 18.0, "fill=\"" + colour(rate) + "\" stroke=\"#999999\"");
    svg.text(lx + 24.0, top + 22.0 * s + 13.0, (s == 4 ? ">= " : "") + tickLabel(100.0 * rate, 0.1) + " %");
  }
  svg.rect(lx, top + 22.0 * 5, 18.0, 18.0, "fill=\"#dddddd\" stroke=\"#999999\"");
  svg.text(lx + 24.0, top + 22.0 * 5 + 13.0, "no trials");
  return svg.finish();
}

}  // namespace walknet::analysis
