#include "walknet/sim_kinematic/sim_node.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "walknet/kinematics/angles.hpp"
#include "walknet/message_bus/process_status.hpp"
#include "walknet/sim_kinematic/sim_messages.hpp"

namespace walknet {
namespace {

constexpr const char* kAgentPrefix = "leg_agent_";

std::chrono::microseconds ceilMicroseconds(Duration d) {
  return std::max(std::chrono::microseconds(0), std::chrono::ceil<std::chrono::microseconds>(d));
}

}  // namespace

SimNode::SimNode(MessageBus& bus, const Clock& clock, World& world, const Channels& channels,
                 SimNodeOptions options)
    : bus_(bus), clock_(clock), world_(world), channels_(channels), options_(std::move(options)) {
  if (options_.rate_hz <= 0) options_.rate_hz = 1.0 / world_.config().dt;
  for (LegId leg : kAllLegs)
    subscriptions_.push_back(bus_.subscribe<leg_command_t>(
        channels_.legCommand(leg), [this, leg](const leg_command_t& msg) { onCommand(leg, msg); }));
  subscriptions_.push_back(
      bus_.subscribe<process_status_t>(channels_.anyStatus(), [this](const process_status_t& msg) { onStatus(msg); }));
  subscriptions_.push_back(bus_.subscribe<emergency_stop_t>(channels_.emergencyStop(), [this](const emergency_stop_t& msg) {
    ++stats_.messages_received;
    if (msg.engaged != emergency_stop_)
      spdlog::warn("emergency stop {} by {}: {}", msg.engaged ? "engaged" : "released", msg.source, msg.reason);
    emergency_stop_ = msg.engaged;
  }));
  started_ = last_status_ = clock_.now();
}

void SimNode::onCommand(LegId leg, const leg_command_t& msg) {
  ++stats_.messages_received;
  const int i = index(leg);
  const std::string& channel = channels_.legCommand(leg).channel;
  if (msg.leg != i) {
    ++stats_.rejected_commands;
    bus_.drops().drop(channel, "leg field is " + std::to_string(msg.leg) + ", expected " + std::to_string(i));
    return;
  }
  if (absent_[i]) {
    absent_[i] = false;
    spdlog::info("leg {} answers again", name(leg));
  }
  if (msg.tick != world_.tick()) {
    ++stats_.stale_commands;
    return;
  }
  if (answered_[i]) {
    ++stats_.duplicate_commands;
    return;
  }
  answered_[i] = true;
  commands_[i] = fromLegCommandMessage(msg);
  last_stance_command_[i] = msg.state == 0 ? commands_[i] : LegCommandInput{};
  if (!commands_[i].valid) {
    ++stats_.rejected_commands;
    bus_.drops().drop(channel, "non-finite joint velocity: the leg keeps its joints still this tick");
  }
}

void SimNode::onStatus(const process_status_t& msg) {
  ++stats_.messages_received;
  const std::string& source = msg.source;
  if (source.rfind(kAgentPrefix, 0) != 0) return;
  const auto leg = parseLeg(std::string_view(source).substr(std::char_traits<char>::length(kAgentPrefix)));
  if (!leg) return;
  const auto state = statusStateFrom(msg.state);
  if (state && readyOrRunning(*state)) ready_[index(*leg)] = true;
}

int SimNode::readyAgents() const { return static_cast<int>(std::count(ready_.begin(), ready_.end(), true)); }

bool SimNode::waitForAgents(const std::function<bool()>& stop) {
  waiting_for_agents_ = true;
  TimePoint last_report = clock_.now();
  while (readyAgents() < options_.wait_for_agents) {
    if (stop()) return false;
    bus_.handle(std::chrono::milliseconds(50));
    maybeReportStatus();
    if (clock_.now() - last_report >= std::chrono::seconds(2)) {
      last_report = clock_.now();
      std::string missing;
      for (LegId leg : kAllLegs)
        if (!ready_[index(leg)]) missing += (missing.empty() ? "" : " ") + std::string(name(leg));
      spdlog::info("lockstep: waiting for {} of {} leg agents; not ready: {}", options_.wait_for_agents - readyAgents(),
                   options_.wait_for_agents, missing);
    }
  }
  waiting_for_agents_ = false;
  return true;
}

void SimNode::publishTick() {
  const std::int64_t tick = world_.tick();
  if (tick != published_tick_) {
    published_tick_ = tick;
    tick_published_ = clock_.now();
  }
  const std::int64_t utime = simUtime(tick, world_.config().dt);
  body_state_t body = toBodyStateMessage(world_.body(), tick, utime);
  body.lockstep = options_.mode == SimMode::Lockstep;
  bus_.publish(channels_.bodyState(), body);
  for (LegId leg : kAllLegs) bus_.publish(channels_.legSensor(leg), toLegSensorMessage(world_.leg(leg), leg, tick, utime));
}

bool SimNode::commandsComplete() {
  const TimePoint now = clock_.now();
  bool complete = true;
  for (LegId leg : kAllLegs) {
    const int i = index(leg);
    if (answered_[i]) continue;
    if (!absent_[i] && now - tick_published_ > fromSeconds(options_.command_timeout)) {
      absent_[i] = true;
      spdlog::warn("leg {} silent for {} s: treated as absent (joints still) until it answers again", name(leg),
                   options_.command_timeout);
    }
    if (!absent_[i]) complete = false;
  }
  return complete;
}

void SimNode::stepWorld() {
  LegCommands commands;
  for (int i = 0; i < kLegCount; ++i) {
    if (answered_[i] && !emergency_stop_ && commands_[i].valid) {
      commands[i] = commands_[i];
      held_for_[i] = 0;
      ++stats_.commands_used;
    } else if (!answered_[i] && !emergency_stop_ && options_.mode == SimMode::Realtime &&
               last_stance_command_[i].valid && held_for_[i] < options_.hold_stance_ticks) {
      commands[i] = last_stance_command_[i];
      ++held_for_[i];
      ++stats_.held_commands;
      ++stats_.commands_missing;
    } else {
      ++stats_.commands_missing;  // invalid => joints still
      if (absent_[i]) ++stats_.absent_leg_ticks;
    }
  }
  world_.step(commands);
  ++stats_.ticks;
  answered_.fill(false);
  commands_.fill(LegCommandInput{});
}

bool SimNode::durationReached() const {
  return options_.duration > 0 && world_.time() >= options_.duration - 1e-9;
}

void SimNode::run(const std::function<bool()>& stop) {
  if (options_.mode == SimMode::Lockstep) {
    if (!waitForAgents(stop)) {
      maybeReportStatus(true);
      if (options_.print_status) std::fprintf(stderr, "%s\n", summaryLine().c_str());
      return;
    }
  }
  started_ = last_status_ = clock_.now();
  ticks_at_last_status_ = 0;
  const Duration period = fromSeconds(1.0 / options_.rate_hz);
  TimePoint next_step = clock_.now() + period;
  for (;;) {
    publishTick();
    if (durationReached() || stop()) break;
    if (options_.mode == SimMode::Lockstep) {
      TimePoint last_publish = clock_.now();
      bool stopped = false;
      while (!commandsComplete()) {
        if (stop()) {
          stopped = true;
          break;
        }
        bus_.handle(std::chrono::milliseconds(5));
        if (clock_.now() - last_publish >= fromSeconds(options_.republish_after)) {
          publishTick();
          ++stats_.republished_ticks;
          last_publish = clock_.now();
        }
        maybeReportStatus();
      }
      if (stopped) break;
    } else {
      for (TimePoint now = clock_.now(); now < next_step; now = clock_.now()) {
        if (stop()) break;
        bus_.handle(std::min<std::chrono::microseconds>(ceilMicroseconds(next_step - now), std::chrono::milliseconds(50)));
      }
      next_step += period;
      if (clock_.now() > next_step) {
        ++stats_.realtime_overruns;
        next_step = clock_.now() + period;
      }
    }
    stepWorld();
    maybeReportStatus();
  }
  maybeReportStatus(true);
  if (options_.print_status) std::fprintf(stderr, "%s\n", summaryLine().c_str());
}

double SimNode::simRate() const {
  const double wall = seconds(clock_.now() - started_);
  return wall > 0 ? world_.time() / wall : 0.0;
}

std::string SimNode::statusLine() const {
  const BodyOutput& b = world_.body();
  char line[256];
  std::snprintf(line, sizeof line, "t=%.2f s  body x=%.3f y=%.3f m yaw=%.1f deg  stance=%d  %.0f ticks/s%s%s%s",
                world_.time(), b.pose.translation.x(), b.pose.translation.y(), b.roll_pitch_yaw.z() * kRadToDeg,
                b.legs_in_stance, tick_rate_, b.fallen ? "  FALLEN" : "", emergency_stop_ ? "  E-STOP" : "",
                waiting_for_agents_ ? "  (waiting for agents)" : "");
  return line;
}

std::string SimNode::summaryLine() const {
  const BodyOutput& b = world_.body();
  const WorldCounters& c = world_.counters();
  std::ostringstream s;
  s.precision(4);
  s << options_.process_name << " done: " << stats_.ticks << " ticks, " << world_.time() << " s simulated in "
    << seconds(clock_.now() - started_) << " s (" << simRate() << " sim s/wall s); body at x=" << b.pose.translation.x()
    << " y=" << b.pose.translation.y() << " m; falls " << c.falls << ", touch-downs " << c.touch_downs
    << ", obstacle hits " << c.obstacle_hits << "; commands used " << stats_.commands_used << ", missing "
    << stats_.commands_missing << " (of them held stance " << stats_.held_commands << "), stale " << stats_.stale_commands << ", duplicate " << stats_.duplicate_commands
    << ", rejected " << stats_.rejected_commands << ", re-sent ticks " << stats_.republished_ticks << ", dropped "
    << bus_.drops().total();
  return s.str();
}

void SimNode::maybeReportStatus(bool force) {
  const TimePoint now = clock_.now();
  const double elapsed = seconds(now - last_status_);
  if (!force && elapsed < options_.status_period) return;
  if (elapsed > 0) tick_rate_ = static_cast<double>(stats_.ticks - ticks_at_last_status_) / elapsed;
  ticks_at_last_status_ = stats_.ticks;
  last_status_ = now;
  ProcessStatus status;
  status.state = waiting_for_agents_                           ? StatusState::Ready
                 : world_.body().fallen || emergency_stop_ ? StatusState::Degraded
                                                           : StatusState::Running;
  status.tick = world_.tick();
  status.rate_hz = tick_rate_;
  status.messages_received = static_cast<int64_t>(stats_.messages_received);
  status.messages_dropped = static_cast<int64_t>(bus_.drops().total());
  status.detail = statusLine();
  publishProcessStatus(bus_, channels_, options_.process_name, status, options_.wall_utime());
  if (options_.print_status && !force) std::fprintf(stderr, "%s\n", status.detail.c_str());
}

}  // namespace walknet
