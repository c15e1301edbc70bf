#include "walknet/analysis/gait_timeline.hpp"

namespace walknet::analysis {
namespace {

// Steps along a tick-sorted series, holding the latest sample at or before each body tick.
template <class Sample, class ContactOf>
std::vector<Contact> holdOntoTicks(const std::vector<std::int64_t>& ticks, const std::vector<Sample>& samples,
                                   ContactOf contact_of) {
  std::vector<Contact> out(ticks.size(), Contact::Unknown);
  std::size_t next = 0;
  Contact current = Contact::Unknown;
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    while (next < samples.size() && samples[next].tick <= ticks[i]) current = contact_of(samples[next++]);
    out[i] = current;
  }
  return out;
}

}  // namespace

std::string toString(StanceSource source) {
  switch (source) {
    case StanceSource::GroundContact: return "ground_contact";
    case StanceSource::ControllerState: return "leg_command";
    case StanceSource::None: return "none";
  }
  return "none";
}

int GaitTimeline::legsInStance(std::size_t i) const {
  int n = 0;
  for (const auto& leg : contact) {
    if (leg[i] == Contact::Unknown) return -1;
    if (leg[i] == Contact::Stance) ++n;
  }
  return n;
}

GaitTimeline buildGaitTimeline(const RunRecord& record, StanceSource prefer) {
  GaitTimeline t;
  t.ticks.reserve(record.body.size());
  t.time_s.reserve(record.body.size());
  for (const BodySample& b : record.body) {
    t.ticks.push_back(b.tick);
    t.time_s.push_back(record.secondsSinceStart(b.utime));
  }
  for (LegId leg : kAllLegs) {
    const int i = index(leg);
    const bool by_state = prefer == StanceSource::ControllerState && !record.command(leg).empty();
    if (!record.sensor(leg).empty() && !by_state) {
      t.source[i] = StanceSource::GroundContact;
      t.contact[i] = holdOntoTicks(t.ticks, record.sensor(leg), [](const LegSensorSample& s) {
        return s.ground_contact ? Contact::Stance : Contact::Swing;
      });
    } else if (!record.command(leg).empty()) {
      t.source[i] = StanceSource::ControllerState;
      t.contact[i] = holdOntoTicks(t.ticks, record.command(leg), [](const LegCommandSample& s) {
        return s.state == ControllerState::Swing ? Contact::Swing : Contact::Stance;
      });
    } else {
      t.source[i] = StanceSource::None;
      t.contact[i].assign(t.ticks.size(), Contact::Unknown);
    }
  }
  return t;
}

LegSteps findSteps(const GaitTimeline& timeline, LegId leg, double window_start_s, double window_end_s) {
  LegSteps steps;
  const auto& contact = timeline.contact[index(leg)];
  // Events in time order: +1 lift-off, -1 touch-down.
  struct Event {
    double t;
    bool lift_off;
  };
  std::vector<Event> events;
  Contact last = Contact::Unknown;
  for (std::size_t i = 0; i < timeline.size(); ++i) {
    const Contact c = contact[i];
    if (c == Contact::Unknown) continue;
    const double t = timeline.time_s[i];
    if (last != Contact::Unknown && c != last && t >= window_start_s && t <= window_end_s) {
      const bool lift_off = c == Contact::Swing;
      events.push_back({t, lift_off});
      (lift_off ? steps.lift_offs : steps.touch_downs).push_back(t);
    }
    last = c;
  }
  for (std::size_t k = 0; k + 1 < events.size(); ++k) {
    if (!events[k].lift_off) continue;
    // Swing and stance alternate, so after a lift-off comes a touch-down, then a lift-off.
    ++steps.complete_swings;
    if (k + 2 < events.size())
      steps.cycles.push_back({events[k].t, events[k + 1].t, events[k + 2].t});
  }
  return steps;
}

}  // namespace walknet::analysis
