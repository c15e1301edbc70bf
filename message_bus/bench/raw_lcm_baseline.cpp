// walknet_lcm_baseline: walknet's traffic pattern and nothing else, the limit against which
// the project's lockstep rate is measured (scripts/latency, docs/performance.md).
//
// One program, one role per process, as the real system runs:
//   --role world       per tick k: BODY_STATE, then the six LEG_SENSOR_<leg>; waits for the
//                      six LEG_COMMAND_<leg> of tick k, then tick k+1 (lockstep); prints
//                      ticks per second at the end;
//   --role agent --leg answers tick k with LEG_COORD_<leg> then LEG_COMMAND_<leg> once it has
//                      its sensors and the body state of tick k and its neighbours' (docs/
//                      channels.md) and the supervisor's messages of tick k-1;
//   --role supervisor  SUPERVISOR_COMMAND once per BODY_STATE, tagged with its tick.
// The same channels, lcm-gen types and sizes as walknet, and nothing else: no signatures,
// no controller, no world. --transport lcm (the default, "raw LCM") goes through LCM's
// own library as a user of LCM would: its udpm receive thread and lcm-gen's decoders.
// --transport walknet goes through walknet's LcmBus (its own udpm socket code, every
// message checked, no key): the pattern on the project's transport. Like the real world
// it re-sends a tick whose commands are incomplete after a while (a datagram lost, an
// agent that started late), and the agents answer a re-sent tick again.
#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "walknet/legs.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/message_bus/topics.hpp"
#include "walknet/program/process_options.hpp"
#include "walknet/program/realtime.hpp"

namespace walknet {
namespace {

using Clock = std::chrono::steady_clock;

// The world re-sends a tick after this long without all six commands (sim_kinematic's
// default --republish-after).
constexpr auto kResendAfter = std::chrono::milliseconds(200);
// Before their first tick, agents and the supervisor announce themselves this often.
constexpr auto kAnnouncePeriod = std::chrono::milliseconds(100);

constexpr std::string_view kAgentPrefix = "leg_agent_";

std::string sourceOf(LegId leg) { return std::string(kAgentPrefix) + std::string(name(leg)); }

process_status_t readyStatus(const std::string& source) {
  process_status_t s{};
  s.source = source;
  s.state = 1;
  s.tick = -1;
  s.controller_state = -1;
  return s;
}

// LCM's own library, as a user of LCM would write it.
class LcmLibraryTransport {
 public:
  explicit LcmLibraryTransport(const std::string& url) : lcm_(url) {
    if (!lcm_.good())
      throw std::runtime_error("LCM cannot open '" + url +
                               "': check the URL (e.g. udpm://239.255.76.67:7667?ttl=0) and that a multicast route "
                               "exists (ip route add 224.0.0.0/4 dev lo)");
  }
  template <class Msg>
  void publish(const Topic<Msg>& topic, const Msg& msg) {
    lcm_.publish(topic.channel, &msg);
  }
  template <class Msg>
  void subscribe(const Topic<Msg>& topic, std::function<void(const Msg&)> handler) {
    auto h = std::make_unique<Handler<Msg>>(std::move(handler));
    lcm_.subscribe(topic.channel, &Handler<Msg>::on, h.get());
    handlers_.push_back(std::move(h));
  }
  int handle(std::chrono::milliseconds timeout) { return lcm_.handleTimeout(static_cast<int>(timeout.count())); }

 private:
  struct AnyHandler {
    virtual ~AnyHandler() = default;
  };
  template <class Msg>
  struct Handler final : AnyHandler {
    explicit Handler(std::function<void(const Msg&)> f) : handle(std::move(f)) {}
    void on(const lcm::ReceiveBuffer*, const std::string&, const Msg* msg) { handle(*msg); }
    std::function<void(const Msg&)> handle;
  };
  lcm::LCM lcm_;
  std::vector<std::unique_ptr<AnyHandler>> handlers_;
};

// walknet's transport without a key.
class WalknetBusTransport {
 public:
  explicit WalknetBusTransport(const std::string& url) : bus_(url) {}
  template <class Msg>
  void publish(const Topic<Msg>& topic, const Msg& msg) {
    bus_.publish(topic, msg);
  }
  template <class Msg>
  void subscribe(const Topic<Msg>& topic, std::function<void(const Msg&)> handler) {
    subscriptions_.push_back(bus_.subscribe(topic, std::move(handler)));
  }
  int handle(std::chrono::milliseconds timeout) { return bus_.handle(timeout); }

 private:
  LcmBus bus_;
  std::vector<Subscription> subscriptions_;
};

template <class Transport>
class World {
 public:
  World(Transport& bus, const Channels& channels) : bus_(bus), channels_(channels) {
    for (LegId leg : kAllLegs)
      bus_.template subscribe<leg_command_t>(channels_.legCommand(leg), [this](const leg_command_t& m) { onCommand(m); });
    bus_.template subscribe<process_status_t>(channels_.anyStatus(), [this](const process_status_t& m) { onStatus(m); });
  }

  // Returns the ticks per second from the first publication of tick 0 to the last command.
  double run(std::int64_t ticks, const std::function<bool()>& stop) {
    while (ready_.size() < kLegCount + 1) {
      if (stop()) return 0.0;
      bus_.handle(std::chrono::milliseconds(50));
    }
    const Clock::time_point started = Clock::now();
    for (tick_ = 0; tick_ < ticks && !stop(); ++tick_) {
      answered_.fill(false);
      publishTick();
      Clock::time_point sent = Clock::now();
      while (!complete() && !stop()) {
        bus_.handle(std::chrono::milliseconds(5));
        if (Clock::now() - sent >= kResendAfter) {
          publishTick();
          ++resent_;
          sent = Clock::now();
        }
      }
    }
    const double wall = std::chrono::duration<double>(Clock::now() - started).count();
    return wall > 0 ? double(tick_) / wall : 0.0;
  }
  std::int64_t ticks() const { return tick_; }
  std::int64_t resent() const { return resent_; }

 private:
  void publishTick() {
    body_state_t body{};
    body.tick = tick_;
    body.utime = tick_ * 10000;
    body.lockstep = 1;
    bus_.publish(channels_.bodyState(), body);
    for (LegId leg : kAllLegs) {
      leg_sensor_t sensor{};
      sensor.tick = tick_;
      sensor.utime = body.utime;
      sensor.leg = static_cast<std::int8_t>(index(leg));
      bus_.publish(channels_.legSensor(leg), sensor);
    }
  }
  bool complete() const {
    for (bool a : answered_)
      if (!a) return false;
    return true;
  }
  void onCommand(const leg_command_t& msg) {
    if (msg.tick == tick_ && msg.leg >= 0 && msg.leg < kLegCount) answered_[static_cast<std::size_t>(msg.leg)] = true;
  }
  void onStatus(const process_status_t& msg) {
    // A set of names bounded by the names it counts: a made-up source cannot grow it.
    const std::string_view source = msg.source;
    if (source == "body_supervisor" ||
        (source.substr(0, kAgentPrefix.size()) == kAgentPrefix && parseLeg(source.substr(kAgentPrefix.size()))))
      ready_.insert(msg.source);
  }

  Transport& bus_;
  const Channels& channels_;
  std::set<std::string> ready_;
  std::array<bool, kLegCount> answered_{};
  std::int64_t tick_ = 0;
  std::int64_t resent_ = 0;
};

template <class Transport>
class Agent {
 public:
  Agent(Transport& bus, const Channels& channels, LegId leg) : bus_(bus), channels_(channels), leg_(leg) {
    for (std::optional<LegId> n : {rostral(leg), caudal(leg), std::optional<LegId>(contralateral(leg))})
      if (n) {
        neighbours_.push_back(*n);
        bus_.template subscribe<leg_coordination_t>(channels_.legCoordination(*n),
                                                    [this](const leg_coordination_t& m) { onCoordination(m); });
      }
    newest_neighbour_.assign(neighbours_.size(), -1);
    bus_.template subscribe<leg_sensor_t>(channels_.legSensor(leg), [this](const leg_sensor_t& m) { onSensor(m); });
    bus_.template subscribe<body_state_t>(channels_.bodyState(), [this](const body_state_t& m) { onBody(m); });
    bus_.template subscribe<supervisor_command_t>(channels_.supervisorCommand(),
                                                  [this](const supervisor_command_t& m) { onSupervisor(m); });
  }
  bool started() const { return sensor_tick_ >= 0; }
  void announce() {
    const process_status_t s = readyStatus(sourceOf(leg_));
    bus_.publish(channels_.status(s.source), s);
  }

 private:
  void onSensor(const leg_sensor_t& msg) {
    if (msg.tick == answered_tick_) return answer();  // a re-sent tick: the same answer again
    sensor_tick_ = msg.tick;
    tryAnswer();
  }
  void onBody(const body_state_t& msg) {
    body_tick_ = msg.tick;
    tryAnswer();
  }
  void onSupervisor(const supervisor_command_t& msg) {
    supervisor_tick_ = std::max(supervisor_tick_, msg.tick);
    tryAnswer();
  }
  void onCoordination(const leg_coordination_t& msg) {
    for (std::size_t i = 0; i < neighbours_.size(); ++i)
      if (index(neighbours_[i]) == msg.leg) newest_neighbour_[i] = std::max(newest_neighbour_[i], msg.tick);
    tryAnswer();
  }
  void tryAnswer() {
    const std::int64_t k = sensor_tick_;
    if (k < 0 || k == answered_tick_ || body_tick_ != k) return;
    if (k > 0) {
      if (supervisor_tick_ < k - 1) return;
      for (std::int64_t n : newest_neighbour_)
        if (n < k - 1) return;
    }
    coordination_ = leg_coordination_t{};
    coordination_.tick = k;
    coordination_.leg = static_cast<std::int8_t>(index(leg_));
    coordination_.heartbeat = ++heartbeat_;
    command_ = leg_command_t{};
    command_.tick = k;
    command_.leg = coordination_.leg;
    answered_tick_ = k;
    answer();
  }
  // Coordination first, as the real agent does: a neighbour's next tick waits for it.
  void answer() {
    bus_.publish(channels_.legCoordination(leg_), coordination_);
    bus_.publish(channels_.legCommand(leg_), command_);
  }

  Transport& bus_;
  const Channels& channels_;
  LegId leg_;
  std::vector<LegId> neighbours_;
  std::vector<std::int64_t> newest_neighbour_;
  std::int64_t sensor_tick_ = -1, body_tick_ = -1, supervisor_tick_ = -1, answered_tick_ = -1;
  std::int64_t heartbeat_ = 0;
  leg_coordination_t coordination_{};
  leg_command_t command_{};
};

template <class Transport>
class Supervisor {
 public:
  Supervisor(Transport& bus, const Channels& channels) : bus_(bus), channels_(channels) {
    bus_.template subscribe<body_state_t>(channels_.bodyState(), [this](const body_state_t& m) { onBody(m); });
  }
  bool started() const { return seq_ > 0; }
  void announce() {
    const process_status_t s = readyStatus("body_supervisor");
    bus_.publish(channels_.status(s.source), s);
  }

 private:
  void onBody(const body_state_t& msg) {
    supervisor_command_t c{};
    c.tick = msg.tick;
    c.utime = msg.utime;
    c.seq = ++seq_;
    c.walking_on = 1;
    c.v_ref = 0.15;
    bus_.publish(channels_.supervisorCommand(), c);
  }

  Transport& bus_;
  const Channels& channels_;
  std::int64_t seq_ = 0;
};

// Agents and the supervisor: announce until the first tick, then serve until stopped or
// until the world has been silent for `idle_exit`.
template <class Transport, class Role>
void serve(Transport& bus, Role& role, std::chrono::duration<double> idle_exit) {
  Clock::time_point last_announce{}, last_message = Clock::now();
  while (!stopRequested()) {
    if (!role.started() && Clock::now() - last_announce >= kAnnouncePeriod) {
      role.announce();
      last_announce = Clock::now();
    }
    if (bus.handle(std::chrono::milliseconds(20)) > 0) last_message = Clock::now();
    if (role.started() && Clock::now() - last_message >= idle_exit) return;
  }
}

// Runs `role` on `transport`; the process's exit code.
template <class Transport>
int runRole(const std::string& role, const std::string& leg_name, std::int64_t ticks, double idle_exit_s,
            const BusOptions& options) {
  const Channels channels(options.prefix);
  Transport bus(options.lcm_url);
  installStopHandlers();
  const std::chrono::duration<double> idle_exit(idle_exit_s);
  if (role == "world") {
    World<Transport> world(bus, channels);
    const double rate = world.run(ticks, stopRequested);
    std::printf("walknet_lcm_baseline world: %lld ticks at %.1f ticks/s (re-sent ticks %lld)\n",
                static_cast<long long>(world.ticks()), rate, static_cast<long long>(world.resent()));
    return world.ticks() == ticks ? 0 : 1;
  }
  if (role == "supervisor") {
    Supervisor<Transport> supervisor(bus, channels);
    serve(bus, supervisor, idle_exit);
  } else {
    Agent<Transport> agent(bus, channels, *parseLeg(leg_name));
    serve(bus, agent, idle_exit);
  }
  return 0;
}

}  // namespace
}  // namespace walknet

int main(int argc, char** argv) {
  using namespace walknet;
  BusOptions bus_options;
  std::string role, leg_name, transport = "lcm";
  std::int64_t ticks = 2000;
  double idle_exit_s = 3.0;
  CLI::App app{
      "walknet's traffic pattern and nothing else, one role per process: the limit the project's lockstep rate is "
      "compared with (scripts/latency). Start the six agents and the supervisor, then the world; the world prints "
      "its ticks per second."};
  app.add_option("--role", role, "world, agent or supervisor")
      ->required()
      ->check(CLI::IsMember({"world", "agent", "supervisor"}));
  app.add_option("--leg", leg_name, "--role agent: which leg, L1 L2 L3 R1 R2 R3")
      ->check(CLI::IsMember({"L1", "L2", "L3", "R1", "R2", "R3"}));
  app.add_option("--transport", transport,
                 "lcm: LCM's own library (raw LCM); walknet: walknet's LcmBus, messages checked, no key")
      ->capture_default_str()
      ->check(CLI::IsMember({"lcm", "walknet"}));
  app.add_option("--ticks", ticks, "--role world: lockstep ticks to run")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--idle-exit", idle_exit_s, "agents and supervisor: stop once the world was silent this long [s]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  addNetworkOptions(app, bus_options);
  RealtimeOptions realtime_options;  // as the real programs, so the two compare under one scheduler
  addRealtimeOptions(app, realtime_options);
  CLI11_PARSE(app, argc, argv);
  if (role == "agent" && leg_name.empty()) {
    std::fprintf(stderr, "walknet_lcm_baseline: --role agent needs --leg L1|L2|L3|R1|R2|R3\n");
    return 2;
  }
  const RealtimeResult realtime = applyRealtime(realtime_options);
  if (!realtime.applied) std::fprintf(stderr, "walknet_lcm_baseline: %s\n", realtime.warning.c_str());
  try {
    return transport == "lcm" ? runRole<LcmLibraryTransport>(role, leg_name, ticks, idle_exit_s, bus_options)
                              : runRole<WalknetBusTransport>(role, leg_name, ticks, idle_exit_s, bus_options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "walknet_lcm_baseline: %s\n", e.what());
    return 1;
  }
}
