#include "walknet/robustness/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace walknet::robustness {
namespace {

nlohmann::ordered_json optional(const std::optional<double>& v) { return v ? nlohmann::ordered_json(*v) : nullptr; }

std::string percent(double rate, int decimals = 1) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f %%", decimals, 100.0 * rate);
  return text;
}

std::string fixed(double v, int decimals) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

std::string proportion(const Proportion& p) {
  if (p.trials == 0) return "— (none)";
  return percent(p.rate()) + " (" + std::to_string(p.hits) + " of " + std::to_string(p.trials) + "; 95 % CI " +
         percent(p.low()) + "–" + percent(p.high()) + ")";
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double at = q * double(v.size() - 1);
  const std::size_t i = std::size_t(at);
  const double f = at - double(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

std::string distribution(const std::vector<double>& v) {
  if (v.empty()) return "| — | — | — | — | — |";
  std::ostringstream s;
  s << "| " << percent(quantile(v, 0.05)) << " | " << percent(quantile(v, 0.25)) << " | " << percent(quantile(v, 0.5))
    << " | " << percent(quantile(v, 0.75)) << " | " << percent(quantile(v, 0.95)) << " |";
  return s.str();
}

}  // namespace

nlohmann::ordered_json resultsJson(const std::vector<EpisodeRun>& runs) {
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  for (const EpisodeRun& run : runs) {
    const EpisodeResult& r = run.result;
    nlohmann::ordered_json e;
    e["id"] = r.id;
    e["start"] = toString(r.start_kind);
    e["ground"] = toString(r.ground);
    e["pulled"] = r.pulled;
    e["blocked"] = r.blocked;
    e["geometry_changed"] = r.geometry_changed;
    e["fell"] = r.fell;
    e["fall_count"] = r.fall_count;
    e["first_fall_s"] = optional(r.first_fall_s);
    e["fallen_at_end"] = r.fallen_at_end;
    e["path_length_m"] = r.path_length_m;
    e["steps_to_settle"] = r.steps_to_settle ? nlohmann::ordered_json(*r.steps_to_settle) : nullptr;
    e["wall_s"] = r.wall_seconds;
    nlohmann::ordered_json segments = nlohmann::ordered_json::array();
    for (const SegmentResult& s : r.segments) {
      nlohmann::ordered_json j;
      j["from_s"] = s.from_s;
      j["to_s"] = s.to_s;
      j["v_ref"] = s.v_ref;
      j["yaw_rate_ref"] = s.yaw_rate_ref;
      j["judged"] = s.judged;
      j["fell"] = s.fell;
      j["disturbed"] = s.disturbed;
      j["speed_mps"] = optional(s.speed_mps);
      j["yaw_rate_rad_s"] = optional(s.yaw_rate_rad_s);
      j["speed_error"] = optional(s.speed_error);
      j["yaw_rate_error"] = optional(s.yaw_rate_error);
      j["gait_judged"] = s.gait_judged;
      j["gait_from_s"] = s.gait_from_s;
      j["gait"] = s.gait;
      j["fraction_ge4_stance"] = s.fraction_ge4_stance;
      j["duty_factor"] = optional(s.mean_duty_factor);
      j["contralateral_phase"] = {optional(s.contralateral_phase_min), optional(s.contralateral_phase_max)};
      j["back_to_front"] = {s.back_to_front_left, s.back_to_front_right};
      j["ipsilateral_phase"] = nlohmann::ordered_json::array();
      j["ipsilateral_consistency"] = nlohmann::ordered_json::array();
      for (std::size_t i = 0; i < s.ipsilateral_phase.size(); ++i) {
        j["ipsilateral_phase"].push_back(optional(s.ipsilateral_phase[i]));
        j["ipsilateral_consistency"].push_back(optional(s.ipsilateral_consistency[i]));
      }
      segments.push_back(j);
    }
    e["segments"] = segments;
    all.push_back(e);
  }
  return all;
}

analysis::HeatMap fallRateMap(const std::vector<EpisodeRun>& runs) {
  analysis::HeatMap map;
  map.title = "Falls per held reference (not disturbed)";
  map.x_label = "v_ref [m/s]";
  map.y_label = "yaw_rate_ref [rad/s]";
  map.x_lo = 0.0, map.x_hi = 0.5, map.x_cells = 5;
  map.y_lo = -0.5, map.y_hi = 0.5, map.y_cells = 5;
  map.trials.assign(25, 0);
  map.hits.assign(25, 0);
  for (const EpisodeRun& run : runs)
    for (const SegmentResult& s : run.result.segments) {
      if (s.disturbed) continue;
      const int i = std::clamp(int((s.v_ref - map.x_lo) / 0.1), 0, map.x_cells - 1);
      const int j = std::clamp(int((s.yaw_rate_ref - map.y_lo) / 0.2), 0, map.y_cells - 1);
      ++map.trials[std::size_t(i + 5 * j)];
      map.hits[std::size_t(i + 5 * j)] += s.fell ? 1 : 0;
    }
  return map;
}

std::vector<const EpisodeRun*> worstEpisodes(const std::vector<EpisodeRun>& runs, std::size_t count) {
  std::vector<const EpisodeRun*> order;
  for (const EpisodeRun& r : runs) order.push_back(&r);
  auto worstSpeedError = [](const EpisodeRun* r) {
    double worst = 0;
    for (const SegmentResult& s : r->result.segments)
      if (s.judged && s.speed_error) worst = std::max(worst, std::abs(*s.speed_error));
    return worst;
  };
  std::stable_sort(order.begin(), order.end(), [&](const EpisodeRun* a, const EpisodeRun* b) {
    if (a->result.fell != b->result.fell) return a->result.fell;
    if (a->result.fell) return *a->result.first_fall_s < *b->result.first_fall_s;
    return worstSpeedError(a) > worstSpeedError(b);
  });
  order.resize(std::min(count, order.size()));
  return order;
}

std::string reportMarkdown(const std::vector<EpisodeRun>& runs, const BenchmarkFigures& f, const ReportContext& c) {
  std::ostringstream md;
  double simulated = 0;
  for (const EpisodeRun& r : runs) simulated += r.episode.duration_s;
  const bool held = !runs.empty() && runs.front().episode.held_reference;
  md << (held ? "# Gaits from random starts on held references\n\n" : "# Robustness of the walk\n\n")
     << "Written by `walknet_robustness` — do not edit by hand; regenerate with `" << c.command << "`\n"
     << "(`./scripts/robustness` writes this file).\n\n"
     << "## How it is measured\n\n"
     << "Each episode runs the six leg controllers, the kinematic world and the supervisor's setpoint\n"
     << "profile in one thread with the tick rule of the lockstep programs (tests/robustness checks\n"
     << "sampled episodes against the real processes: the same summary). An episode draws, from its\n"
     << "seed:\n\n"
     << "- a **start posture**: every foot at its own step position in [0, 1] (0 = PEP, 1 = AEP;\n"
     << "  `uniform`), all feet at one step position (`same_step`), the two tripods half a step\n"
     << "  apart (`tripod_like`), or every foot anywhere in [−0.35, 1.1] with a stance width\n"
     << "  ±3 cm off the nominal (`workspace`);\n"
     << (held ? "- **one reference**, held from a walking start to the end: v_ref in [0.02, 0.5] m/s,\n"
                "  yaw_rate_ref in [−0.5, 0.5] rad/s with a turning radius v_ref/|yaw_rate_ref| ≥ 0.5 m\n"
                "  (a fifth straight); the episode lasts long enough for 10 stance strokes of a step\n"
                "  length at v_ref (at least `--duration`); no stands and **no disturbances**;\n"
              : "- a **reference profile**: v_ref in [0.02, 0.5] m/s, yaw_rate_ref in [−0.5, 0.5] rad/s\n"
                "  with a turning radius v_ref/|yaw_rate_ref| ≥ 0.5 m (a fifth straight), each held\n"
                "  3–8 s and reached by a step or a 1–3 s ramp; stands (walking_on false, 1–3 s); a\n"
                "  standing start in a fifth of the episodes;\n"
                "- **disturbances**, each in 30 % of the episodes: a pull on the body while walking\n"
                "  (0.2–1 s, up to 0.1 m/s, any direction), one leg's joints frozen in stance (0.5–2 s),\n"
                "  one leg's coxa, femur and tibia each scaled by 0.8–1.2 in the world (the controller\n"
                "  keeps the nominal geometry);\n")
     << "- the **ground**: flat, or compliant everywhere (feet sink 2 cm and drift), half each"
     << (f.no_fall_tiles.trials + f.no_fall_steps.trials > 0
             ? "; with `--ground uneven` (or tiles, steps) instead random tiles 0.1–0.3 m square, tops\n"
               "  uniform in [0, terrain height], or full-width steps up or down by 0.5–1 terrain height\n"
               "  every 0.8–1.5 m (levels within ±2), around a flat start square, half each"
             : "")
     << (f.no_fall_ramps.trials > 0
             ? "; with `--ground ramps` instead full-width ramps up or down by 0.5–1 terrain height over\n"
               "  0.8–1.5 m between level stretches of 0.5–1 m (levels within ±2), ahead of a flat start"
             : "")
     << (f.no_fall_slope.trials > 0
             ? "; with `--ground slope` instead a plane under the start, rising in a random direction by\n"
               "  a gradient in [0, terrain height] (rise per metre) out to 1.8 m each way, level beyond;\n"
               "  the body starts level, 0–6 cm higher than `step.body_height`"
             : "")
     << ".\n\n"
     << "A held reference is judged from 2 s after it began to its end (if that leaves ≥ 2 s),\n"
     << "unless a fall or a disturbance falls in that time. Steps to settle: on the first held\n"
     << "reference, the most lift-offs any leg made before every phase to its neighbours stayed\n"
     << "within 0.1 of a cycle of its final value (needs 6 phase samples per pair).\n\n"
     << "## This run\n\n"
     << runs.size() << " episodes, " << fixed(simulated, 0) << " simulated seconds in " << fixed(c.wall_seconds, 0)
     << " s on " << c.jobs << " threads (" << fixed(simulated / std::max(c.wall_seconds, 1e-9) / c.jobs, 0)
     << " simulated s per wall s per thread); " << c.machine << ".\n\n";
  md << "## Falls\n\n"
     << "| | episodes without a fall |\n|---|---|\n"
     << "| all | " << proportion(f.no_fall) << " |\n"
     << "| flat ground | " << proportion(f.no_fall_flat) << " |\n"
     << "| compliant ground | " << proportion(f.no_fall_compliant) << " |\n";
  if (f.no_fall_tiles.trials > 0) md << "| tiles | " << proportion(f.no_fall_tiles) << " |\n";
  if (f.no_fall_steps.trials > 0) md << "| steps | " << proportion(f.no_fall_steps) << " |\n";
  if (f.no_fall_ramps.trials > 0) md << "| ramps | " << proportion(f.no_fall_ramps) << " |\n";
  if (f.no_fall_slope.trials > 0) md << "| slope | " << proportion(f.no_fall_slope) << " |\n";
  md << "| of those that fell: upright at the end | " << proportion(f.stood_up) << " |\n\n";
  std::map<std::string, Proportion> by_kind;
  for (const EpisodeRun& run : runs) {
    const EpisodeResult& r = run.result;
    std::vector<std::string> kinds = {"start " + toString(r.start_kind)};
    if (r.pulled) kinds.push_back("pulled while walking");
    if (r.blocked) kinds.push_back("a stance blocked");
    if (r.geometry_changed) kinds.push_back("a leg's geometry changed");
    if (!r.pulled && !r.blocked && !r.geometry_changed) kinds.push_back("no disturbance");
    for (const std::string& k : kinds) {
      ++by_kind[k].trials;
      by_kind[k].hits += r.fell ? 0 : 1;
    }
  }
  md << "| episodes with | without a fall |\n|---|---|\n";
  for (const auto& [kind, p] : by_kind) md << "| " << kind << " | " << proportion(p) << " |\n";
  md << "\n![fall rate](" << c.heat_map_file << ")\n\n";
  md << "## Following the references\n\n"
     << "Each held reference with walking on, from 2 s after it began to its end, without a fall or\n"
     << "a disturbance in that time. Speed error (speed − v_ref) / v_ref, the speed being the mean\n"
     << "of the body's velocity along its axis (on compliant ground the body jitters as the feet\n"
     << "drift: that lengthens its path, not this); yaw-rate error (yaw rate − reference) /\n"
     << "max(|reference|, 0.1 rad/s), the yaw rate being the heading change over the time.\n\n"
     << "| | within the bound | 5 % | 25 % | median | 75 % | 95 % |\n|---|---|---|---|---|---|---|\n"
     << "| speed (±10 %) | " << proportion(f.speed_within_10) << " " << distribution(f.speed_errors) << "\n"
     << "| yaw rate (±25 %) | " << proportion(f.yaw_within_25) << " " << distribution(f.yaw_rate_errors) << "\n\n";
  md << "## Gaits from random starts\n\n"
     << (held ? "Judged in each episode from the time every leg has made its fifth step (lift-off) to the end, "
                "if every leg makes two more complete cycles in that time.\n\n"
              : "Judged over each held reference's judged time (above); at v_ref ≤ 0.1 m/s a step takes 2–8 s, so "
                "few of these 3–8 s references leave a gait time to settle: `--held` measures that.\n\n")
     << "| | |\n|---|---|\n"
     << "| v_ref ≤ 0.1 m/s: ≥ 4 legs down ≥ 95 % of the time, back-to-front waves on both sides, contralateral phases 0.5 ± 0.15 | "
     << proportion(f.slow_gait) << " |\n"
     << "| ... walking straight (yaw_rate_ref 0) | " << proportion(f.slow_gait_straight) << " |\n"
     << "| ... turning | " << proportion(f.slow_gait_turning) << " |\n"
     << "| v_ref ≥ 0.4 m/s: tripod | " << proportion(f.fast_tripod) << " |\n"
     << "| gait settled within 5 steps of each leg (first reference) | " << proportion(f.settled_within_5) << " |\n\n";
  std::map<int, std::map<std::string, int>> gaits;
  for (const EpisodeRun& run : runs)
    for (const SegmentResult& s : run.result.segments)
      if (s.gait_judged) ++gaits[std::min(4, int(s.v_ref / 0.1))][s.gait];
  md << "Gait the analyser names, per v_ref band (gait-judged references):\n\n"
     << "| v_ref [m/s] | wave | tetrapod | tripod | irregular |\n|---|---|---|---|---|\n";
  for (const auto& [band, names] : gaits) {
    md << "| " << fixed(0.1 * band, 1) << "–" << fixed(0.1 * (band + 1), 1);
    for (const char* g : {"wave", "tetrapod", "tripod", "irregular"}) {
      const auto it = names.find(g);
      md << " | " << (it == names.end() ? 0 : it->second);
    }
    md << " |\n";
  }
  md << "\n## Worst episodes\n\n";
  if (!c.failing_dir.empty())
    md << "The episodes below that fell are in `" << c.failing_dir
       << "` as scenario files (every one that fell is in failing/ of the run's --out):\n"
       << "`./scripts/walk --scenario FILE` replays one with the programs.\n\n";
  for (const auto& [id, picture] : c.worst) {
    const auto run = std::find_if(runs.begin(), runs.end(), [&](const EpisodeRun& r) { return r.episode.id == id; });
    if (run == runs.end()) continue;
    const EpisodeResult& r = run->result;
    md << "### " << id << "\n\nstart " << toString(r.start_kind) << ", " << toString(r.ground) << " ground"
       << (r.pulled ? ", pulled" : "") << (r.blocked ? ", a stance blocked" : "")
       << (r.geometry_changed ? ", a leg's geometry changed" : "") << "; "
       << (r.fell ? "first fall at " + fixed(*r.first_fall_s, 2) + " s, " + std::to_string(r.fall_count) + " falls"
                  : std::string("no fall"))
       << ".\n\n![gait diagram of " << id << "](" << picture << ")\n\n";
  }
  return md.str();
}

}  // namespace walknet::robustness
