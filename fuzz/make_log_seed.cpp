// Writes the seed logs of fuzz/corpus/lcm_log/: a short run (6 ticks of body state, leg
// sensors and commands, supervisor commands, a fault, a status message) as lcm-logger
// would write it, and two damaged copies. Built with WALKNET_FUZZ (not part of
// walknet_fuzzers): cmake --build build-fuzz --target walknet_make_log_seed &&
// build-fuzz/fuzz/walknet_make_log_seed fuzz/corpus/lcm_log
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "walknet/analysis/lcm_log_file.hpp"
#include "walknet/body_state_t.hpp"
#include "walknet/fault_t.hpp"
#include "walknet/leg_command_t.hpp"
#include "walknet/leg_sensor_t.hpp"
#include "walknet/process_status_t.hpp"
#include "walknet/supervisor_command_t.hpp"

namespace {

using walknet::analysis::LcmLogEvent;

std::vector<std::uint8_t> log_bytes;
std::int64_t event_number = 0;

template <class Msg>
void write(const std::string& channel, const Msg& msg) {
  LcmLogEvent e;
  e.event_number = event_number++;
  e.timestamp_us = 1'700'000'000'000'000 + 1000 * e.event_number;
  e.channel = channel;
  e.data.resize(static_cast<std::size_t>(msg.getEncodedSize()));
  msg.encode(e.data.data(), 0, static_cast<int>(e.data.size()));
  const auto bytes = walknet::analysis::encodeLcmLogEvent(e);
  log_bytes.insert(log_bytes.end(), bytes.begin(), bytes.end());
}

void save(const std::string& file, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(file, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  const char* legs[] = {"L1", "L2", "L3", "R1", "R2", "R3"};
  walknet::supervisor_command_t cmd{};
  cmd.tick = -1;
  cmd.walking_on = true;
  cmd.v_ref = 0.15;
  write("SUPERVISOR_COMMAND", cmd);
  for (int tick = 0; tick < 6; ++tick) {
    for (int leg = 0; leg < 6; ++leg) {
      walknet::leg_sensor_t s{};
      s.utime = tick * 10000;
      s.tick = tick;
      s.leg = static_cast<std::int8_t>(leg);
      s.angle[0] = 0.01 * tick;
      s.angle[1] = -0.3;
      s.angle[2] = 0.5;
      s.ground_contact = ((tick / 10) + leg) % 2 == 0;
      write(std::string("LEG_SENSOR_") + legs[leg], s);
      walknet::leg_command_t c{};
      c.utime = s.utime;
      c.tick = tick;
      c.leg = s.leg;
      c.velocity[0] = 0.2;
      c.state = s.ground_contact ? 0 : 1;
      write(std::string("LEG_COMMAND_") + legs[leg], c);
    }
    walknet::body_state_t b{};
    b.utime = tick * 10000;
    b.tick = tick;
    b.position[0] = 0.0015 * tick;
    b.height = 0.2;
    b.legs_in_stance = 3;
    b.supported = true;
    b.stability_margin = 0.03;
    write("BODY_STATE", b);
  }
  walknet::fault_t f{};
  f.source = "sim_kinematic";
  f.reason = "a fault";
  f.active = true;
  write("FAULT", f);
  walknet::process_status_t st{};
  st.source = "sim_kinematic";
  write("STATUS_sim_kinematic", st);

  save(dir + "/short_run.lcmlog", log_bytes);
  save(dir + "/cut_off.lcmlog", std::vector<std::uint8_t>(log_bytes.begin(), log_bytes.end() - 37));
  std::vector<std::uint8_t> garbage(log_bytes.begin(), log_bytes.begin() + 1500);
  for (int i = 0; i < 64; ++i) garbage.push_back(static_cast<std::uint8_t>(i * 37));
  garbage.insert(garbage.end(), log_bytes.begin() + 1500, log_bytes.end());
  save(dir + "/garbage_inside.lcmlog", garbage);
  // One body state alone: the smallest log readRunLog accepts.
  const std::size_t run_bytes = log_bytes.size();
  log_bytes.clear();
  write("BODY_STATE", walknet::body_state_t{});
  save(dir + "/one_body_state.lcmlog", log_bytes);
  std::printf("%zu bytes, %lld events\n", run_bytes, static_cast<long long>(event_number - 1));
  return 0;
}
