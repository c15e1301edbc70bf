#pragma once
// A line plot of a few quantities against one (e.g. step period, stance and swing duration
// against the speed of a sweep of runs), and a heat map of a rate over two (the fall rate
// over v_ref and yaw_rate_ref of the robustness benchmark), as SVG text.

#include <string>
#include <utility>
#include <vector>

namespace walknet::analysis {

struct PlotSeries {
  std::string label;
  std::vector<std::pair<double, double>> points;  // (x, y), drawn in the order given
};

struct XyPlotOptions {
  std::string title;
  std::string x_label;
  std::string y_label;
  double width_px = 640.0;
  double height_px = 400.0;
  bool y_from_zero = true;  // the y axis starts at 0 (durations), else at the data's minimum
};

std::string xyPlotSvg(const std::vector<PlotSeries>& series, const XyPlotOptions& options);

// Cells of a regular grid over [x_lo, x_hi] x [y_lo, y_hi]: cell (i, j) covers the i-th of
// x_cells columns and the j-th of y_cells rows (j = 0 at y_lo). Each cell shows
// hits / trials, white (0) to red (>= rate_full), grey without trials, with both numbers.
struct HeatMap {
  std::string title, x_label, y_label;
  double x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;
  int x_cells = 1, y_cells = 1;
  std::vector<int> trials, hits;  // x_cells * y_cells, index i + x_cells * j
  double rate_full = 0.1;
};

std::string heatMapSvg(const HeatMap& map);

}  // namespace walknet::analysis
