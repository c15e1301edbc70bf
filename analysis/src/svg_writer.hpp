#pragma once
// A few SVG primitives with fixed number formatting, so that the same run always gives the
// same file byte for byte. Private to analysis_core.

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

namespace walknet::analysis {

inline std::string svgNumber(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", std::abs(v) < 0.005 ? 0.0 : v);
  return buffer;
}

inline std::string svgEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

class SvgWriter {
 public:
  SvgWriter(double width, double height) {
    out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << svgNumber(width) << "\" height=\""
         << svgNumber(height) << "\" viewBox=\"0 0 " << svgNumber(width) << ' ' << svgNumber(height)
         << "\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"12\">\n"
         << "<rect x=\"0\" y=\"0\" width=\"" << svgNumber(width) << "\" height=\"" << svgNumber(height)
         << "\" fill=\"white\"/>\n";
  }

  void rect(double x, double y, double w, double h, const std::string& style) {
    out_ << "<rect x=\"" << svgNumber(x) << "\" y=\"" << svgNumber(y) << "\" width=\"" << svgNumber(w)
         << "\" height=\"" << svgNumber(h) << "\" " << style << "/>\n";
  }
  void line(double x1, double y1, double x2, double y2, const std::string& style) {
    out_ << "<line x1=\"" << svgNumber(x1) << "\" y1=\"" << svgNumber(y1) << "\" x2=\"" << svgNumber(x2)
         << "\" y2=\"" << svgNumber(y2) << "\" " << style << "/>\n";
  }
  void circle(double x, double y, double r, const std::string& style) {
    out_ << "<circle cx=\"" << svgNumber(x) << "\" cy=\"" << svgNumber(y) << "\" r=\"" << svgNumber(r) << "\" "
         << style << "/>\n";
  }
  // An open polyline, or a closed polygon.
  void path(const std::vector<Eigen::Vector2d>& points, bool closed, const std::string& style) {
    if (points.empty()) return;
    out_ << (closed ? "<polygon" : "<polyline") << " points=\"";
    for (std::size_t i = 0; i < points.size(); ++i)
      out_ << (i ? " " : "") << svgNumber(points[i].x()) << ',' << svgNumber(points[i].y());
    out_ << "\" " << style << "/>\n";
  }
  void text(double x, double y, const std::string& text, const std::string& style = "") {
    out_ << "<text x=\"" << svgNumber(x) << "\" y=\"" << svgNumber(y) << "\" " << style << ">" << svgEscape(text)
         << "</text>\n";
  }
  std::string finish() {
    out_ << "</svg>\n";
    return out_.str();
  }

 private:
  std::ostringstream out_;
};

// A tick spacing of 1, 2 or 5 times a power of ten that puts at most max_ticks ticks on span.
inline double niceStep(double span, int max_ticks) {
  if (!(span > 0.0)) return 1.0;
  const double raw = span / max_ticks;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw) return m * magnitude;
  return 10.0 * magnitude;
}

// The label of a tick, with as many decimals as the step needs.
inline std::string tickLabel(double value, double step) {
  const int decimals = step >= 1.0 ? 0 : int(std::ceil(-std::log10(step) - 1e-9));
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, std::abs(value) < 1e-9 ? 0.0 : value);
  return buffer;
}

// A plot of a quantity against time: the frame in pixels, the time axis from 0 to t_end,
// the value axis from 0 to y_max (values outside are clamped to the frame).
struct TimePlot {
  double left, top, width, height, t_end, y_max;
  double x(double t) const { return left + width * std::clamp(t, 0.0, t_end) / t_end; }
  double y(double v) const { return top + height * (1.0 - std::clamp(v, 0.0, y_max) / y_max); }
  // Light grid lines with their labels along both axes.
  void grid(SvgWriter& svg) const {
    const double t_step = niceStep(t_end, 10), y_step = niceStep(y_max, 5);
    for (double t = 0.0; t <= t_end + 1e-9; t += t_step) {
      svg.line(x(t), top, x(t), top + height, "stroke=\"#eeeeee\"");
      svg.text(x(t), top + height + 15.0, tickLabel(t, t_step), "text-anchor=\"middle\"");
    }
    for (double v = 0.0; v <= y_max + 1e-9; v += y_step) {
      svg.line(left, y(v), left + width, y(v), "stroke=\"#eeeeee\"");
      svg.text(left - 5.0, y(v) + 4.0, tickLabel(v, y_step), "text-anchor=\"end\"");
    }
  }
};

}  // namespace walknet::analysis
