// walknet_behaviour: the behaviour scenarios' helper (docs/behaviour.md).
//   run-options SCENARIO         the scenario's `run:` defaults as scripts/walk options
//   check SCENARIO SUMMARY       its `expect:` claims against the run's summary.json
//   sweep --x F --y F... S...    a table (markdown) and an SVG plot of fields of several summaries
#include <CLI/CLI.hpp>

#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "walknet/analysis/expectations.hpp"
#include "walknet/analysis/sweep_plot.hpp"
#include "walknet/config_file.hpp"

namespace {

using walknet::ConfigNode;
using namespace walknet::analysis;

nlohmann::json readSummary(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file + " (did the run finish? scripts/walk writes it)");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file + " is not valid JSON: " + e.what());
  }
}

// `run: {duration, v_ref, yaw_rate}` as scripts/walk options, only the keys given.
int runOptions(const std::string& scenario) {
  const ConfigNode root = ConfigNode::loadFile(scenario);
  const auto run = root.optional("run");
  if (!run) return 0;
  run->allowOnly({"duration", "v_ref", "yaw_rate"});
  std::ostringstream out;
  if (const auto d = run->optional("duration")) out << " --duration " << d->positive();
  if (const auto v = run->optional("v_ref")) out << " --v-ref " << v->number();
  if (const auto y = run->optional("yaw_rate")) out << " --yaw-rate " << y->number();
  std::cout << (out.str().empty() ? "" : out.str().substr(1)) << "\n";
  return 0;
}

int check(const std::string& scenario, const std::string& summary_file) {
  const ConfigNode root = ConfigNode::loadFile(scenario);
  const auto expect = root.optional("expect");
  if (!expect) throw walknet::ConfigError(scenario + ": expect: missing (a behaviour scenario states its claim there)");
  const std::vector<ClaimResult> results = checkExpectations(*expect, readSummary(summary_file));
  std::cout << describeClaims(results);
  for (const ClaimResult& r : results)
    if (!r.passed) return 1;
  return 0;
}

std::string cell(const nlohmann::json* v) {
  if (!v || v->is_null()) return "-";
  if (v->is_number()) {
    std::ostringstream s;
    s << std::setprecision(3) << v->get<double>();
    return s.str();
  }
  return v->is_string() ? v->get<std::string>() : v->dump();
}

int sweep(const std::string& x_field, const std::vector<std::string>& y_fields, const std::vector<std::string>& files,
          const std::string& plot_file, const XyPlotOptions& plot) {
  std::vector<nlohmann::json> summaries;
  for (const std::string& f : files) summaries.push_back(readSummary(f));
  std::cout << "| " << x_field;
  for (const std::string& y : y_fields) std::cout << " | " << y;
  std::cout << " |\n|---";
  for (std::size_t i = 0; i < y_fields.size(); ++i) std::cout << "|---";
  std::cout << "|\n";
  std::vector<PlotSeries> series;
  for (const std::string& y : y_fields) series.push_back({y, {}});
  for (const nlohmann::json& s : summaries) {
    const nlohmann::json* x = findField(s, x_field);
    std::cout << "| " << cell(x);
    for (std::size_t i = 0; i < y_fields.size(); ++i) {
      const nlohmann::json* y = findField(s, y_fields[i]);
      std::cout << " | " << cell(y);
      if (x && x->is_number() && y && y->is_number()) series[i].points.emplace_back(x->get<double>(), y->get<double>());
    }
    std::cout << " |\n";
  }
  if (!plot_file.empty()) {
    std::ofstream out(plot_file);
    out << xyPlotSvg(series, plot);
    if (!out) throw std::runtime_error("cannot write " + plot_file);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Helper of the behaviour scenarios (config/scenarios/behaviour/, docs/behaviour.md): the run "
               "defaults of a scenario, its expect: claims checked against summary.json, sweep tables and plots."};
  app.require_subcommand(1);
  std::string scenario, summary, x_field, plot_file;
  std::vector<std::string> y_fields, files;
  XyPlotOptions plot;
  plot.y_label = "";

  auto* run_cmd = app.add_subcommand("run-options", "print the scenario's run: {duration, v_ref, yaw_rate} as scripts/walk options");
  run_cmd->add_option("scenario", scenario, "scenario file")->required()->check(CLI::ExistingFile);
  auto* check_cmd = app.add_subcommand("check", "check the scenario's expect: claims against a summary.json; exit 1 if one fails");
  check_cmd->add_option("scenario", scenario, "scenario file")->required()->check(CLI::ExistingFile);
  check_cmd->add_option("summary", summary, "summary.json of the run (walknet_analyse)")->required();
  auto* sweep_cmd = app.add_subcommand("sweep", "print a markdown table of summary fields and optionally plot them against --x");
  sweep_cmd->add_option("--x", x_field, "summary field of the x axis, e.g. mean_speed_mps")->required();
  sweep_cmd->add_option("--y", y_fields, "summary field to tabulate and plot, e.g. leg_means.stance_duration_s (repeat --y for more)")
      ->required()
      ->allow_extra_args(false);
  sweep_cmd->add_option("--plot", plot_file, "write an SVG plot here");
  sweep_cmd->add_option("--title", plot.title, "title of the plot");
  sweep_cmd->add_option("--x-label", plot.x_label, "x axis label (default: --x)");
  sweep_cmd->add_option("--y-label", plot.y_label, "y axis label");
  sweep_cmd->add_flag("!--y-not-from-zero", plot.y_from_zero, "let the y axis start at the data's minimum");
  sweep_cmd->add_option("summaries", files, "summary.json files, one row each, in this order")->required();
  CLI11_PARSE(app, argc, argv);

  try {
    if (*run_cmd) return runOptions(scenario);
    if (*check_cmd) return check(scenario, summary);
    if (plot.x_label.empty()) plot.x_label = x_field;
    return sweep(x_field, y_fields, files, plot_file, plot);
  } catch (const std::exception& e) {
    std::cerr << "walknet_behaviour: error: " << e.what() << "\n";
    return 2;
  }
}
