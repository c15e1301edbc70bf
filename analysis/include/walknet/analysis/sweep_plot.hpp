#pragma once
// A line plot of a few quantities against one (e.g. step period, stance and swing duration
// against the speed of a sweep of runs), as SVG text.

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

}  // namespace walknet::analysis
