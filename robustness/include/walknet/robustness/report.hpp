#pragma once
// The robustness benchmark's outputs (docs/robustness.md is one of them): every episode's
// result as JSON, the figures as Markdown with a heat map of the fall rate over the
// references, and the gait diagrams of the worst episodes.

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "walknet/analysis/sweep_plot.hpp"
#include "walknet/robustness/benchmark.hpp"

namespace walknet::robustness {

nlohmann::ordered_json resultsJson(const std::vector<EpisodeRun>& runs);

// Held references (not disturbed) by v_ref and yaw_rate_ref: how many, how many fell.
analysis::HeatMap fallRateMap(const std::vector<EpisodeRun>& runs);

struct ReportContext {
  std::string command;          // how the report was made
  std::string machine;          // where
  double wall_seconds = 0.0;
  int jobs = 1;
  std::string heat_map_file;    // relative to the report
  std::vector<std::pair<std::string, std::string>> worst;  // (episode id, gait diagram file)
  std::string failing_dir;      // where the failing episodes' scenario files are
};

// The episodes that fell, earliest fall first, then the largest speed errors.
std::vector<const EpisodeRun*> worstEpisodes(const std::vector<EpisodeRun>& runs, std::size_t count);

std::string reportMarkdown(const std::vector<EpisodeRun>& runs, const BenchmarkFigures& figures,
                           const ReportContext& context);

}  // namespace walknet::robustness
