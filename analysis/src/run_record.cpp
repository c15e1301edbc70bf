#include "walknet/analysis/run_record.hpp"

#include <algorithm>
#include <cmath>

namespace walknet::analysis {
namespace {

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

// Stable sort by tick, then keep the first sample of every tick; returns how many went.
template <class Sample, class TickOf>
std::uint64_t sortAndDropRepeats(std::vector<Sample>& samples, TickOf tick_of) {
  std::stable_sort(samples.begin(), samples.end(),
                   [&](const Sample& a, const Sample& b) { return tick_of(a) < tick_of(b); });
  const auto end = std::unique(samples.begin(), samples.end(),
                               [&](const Sample& a, const Sample& b) { return tick_of(a) == tick_of(b); });
  const auto dropped = static_cast<std::uint64_t>(samples.end() - end);
  samples.erase(end, samples.end());
  return dropped;
}

}  // namespace

void RunRecordBuilder::addBody(const BodySample& sample) {
  // The stability margin may legitimately be -infinity (fewer than three feet down); the
  // pose and speeds may not.
  if (!finite(sample.position) || !finite(sample.roll_pitch_yaw) || !std::isfinite(sample.forward_speed) ||
      !std::isfinite(sample.yaw_rate) || !std::isfinite(sample.height) || std::isnan(sample.stability_margin)) {
    ++record_.rejected_samples;
    return;
  }
  record_.body.push_back(sample);
}

void RunRecordBuilder::addSensor(LegId leg, const LegSensorSample& sample) {
  if (!finite(sample.angles)) {
    ++record_.rejected_samples;
    return;
  }
  record_.sensors[index(leg)].push_back(sample);
}

void RunRecordBuilder::addCommand(LegId leg, const LegCommandSample& sample) {
  record_.commands[index(leg)].push_back(sample);
}

void RunRecordBuilder::addSupervisor(const SupervisorSample& sample) {
  if (!std::isfinite(sample.v_ref) || !std::isfinite(sample.yaw_rate_ref)) {
    ++record_.rejected_samples;
    return;
  }
  record_.supervisor.push_back(sample);
}

void RunRecordBuilder::addFault(bool active) {
  if (active) ++record_.active_fault_count;
}

RunRecord RunRecordBuilder::build() && {
  RunRecord& r = record_;
  r.duplicate_ticks += sortAndDropRepeats(r.body, [](const BodySample& s) { return s.tick; });
  for (auto& series : r.sensors)
    r.duplicate_ticks += sortAndDropRepeats(series, [](const LegSensorSample& s) { return s.tick; });
  for (auto& series : r.commands)
    r.duplicate_ticks += sortAndDropRepeats(series, [](const LegCommandSample& s) { return s.tick; });
  // Several commands may apply from the same tick; the last one logged is the one in force.
  std::stable_sort(r.supervisor.begin(), r.supervisor.end(),
                   [](const SupervisorSample& a, const SupervisorSample& b) { return a.from_tick < b.from_tick; });
  return std::move(record_);
}

std::vector<const SupervisorSample*> commandsInForce(const RunRecord& record) {
  std::vector<const SupervisorSample*> in_force(record.body.size(), nullptr);
  std::size_t next = 0;
  const SupervisorSample* current = nullptr;
  for (std::size_t i = 0; i < record.body.size(); ++i) {
    while (next < record.supervisor.size() && record.supervisor[next].from_tick <= record.body[i].tick)
      current = &record.supervisor[next++];
    in_force[i] = current;
  }
  return in_force;
}

}  // namespace walknet::analysis
