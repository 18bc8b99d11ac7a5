#include "render/scene/story_captions.h"

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "sim/node_names.h"

namespace loopscope {

namespace {

// Seconds with one decimal, or none for a whole number ("300 s", "64.2 s").
std::string seconds_text(double s) {
  char buf[48];
  if (std::isfinite(s) && s == std::floor(s) && std::fabs(s) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", s);
  } else {
    std::snprintf(buf, sizeof buf, "%.1f", s);
  }
  return buf;
}

std::string one_decimal(double s) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.1f", s);
  return buf;
}

// A recalculation's outcome: what it excluded (or, with memory, remembers) and where the new
// route goes first.
std::string reroute_result(const StoryEvent& e, const Network& g, const NodeNames& names,
                           bool memory) {
  const std::string set = story_node_set(g, names, e.excluded);
  if (!e.route_found) return "no route around " + set;
  const int via = e.route.size() >= 2 ? e.route[1] : -1;
  if (memory) {
    return "remembers " + set + (via >= 0 ? ": route via " + story_node_name(g, names, via) : "");
  }
  return "new route excludes " + set;
}

std::string reroute_text(const StoryEvent& e, const Network& g, const NodeNames& names,
                         bool memory) {
  const std::string result = reroute_result(e, g, names, memory);
  if (e.reason == RerouteReason::kSelf) {
    if (e.route_found && e.backtrack_to >= 0) {
      return "backs off to " + story_node_name(g, names, e.backtrack_to) + ", " + result;
    }
    return e.route_found ? "reroutes, " + result : result + ": waits";
  }
  const std::string heard =
      e.heard >= 0 ? "hears of " + story_node_name(g, names, e.heard) : "hears of an obstacle";
  return heard + ", " + (e.route_found ? result : result + ": keeps its route");
}

std::string event_text(const StoryEvent& e, const TraceHeader& h, const NodeNames& names) {
  const Network& g = h.network;
  switch (e.kind) {
    case StoryKind::kDepart:
      return "departs from " + story_node_name(g, names, e.node) +
             (e.destination >= 0 ? " for " + story_node_name(g, names, e.destination)
                                 : std::string());
    case StoryKind::kBlocked:
      return "blocked at " + story_node_name(g, names, e.node) +
             (e.nth > 1 ? " (" + ordinal(e.nth) + " time)" : std::string());
    case StoryKind::kReroute:
      return reroute_text(e, g, names, h.config.memory);
    case StoryKind::kUnblocked:
      return e.unblock == UnblockReason::kCleared
                 ? "obstacle " + story_node_name(g, names, e.node) + " cleared: drives on"
                 : "waited " + seconds_text(h.config.clearance_s) + " s at " +
                       story_node_name(g, names, e.node) + ": drives on";
    case StoryKind::kFinish:
      return "arrived at " + story_node_name(g, names, e.node);
  }
  return "";
}

// The header's "scenario" object (optional): how the draw was made.
struct DrawInfo {
  std::string pattern;
  int trial = -1;
};

DrawInfo draw_info(const TraceHeader& h) {
  DrawInfo d;
  const nlohmann::json j = nlohmann::json::parse(h.text, nullptr, false);
  if (!j.is_object() || !j.contains("scenario") || !j["scenario"].is_object()) return d;
  const nlohmann::json& s = j["scenario"];
  if (s.contains("pattern") && s["pattern"].is_string())
    d.pattern = s["pattern"].get<std::string>();
  if (s.contains("trial") && s["trial"].is_number_integer()) d.trial = s["trial"].get<int>();
  return d;
}

int count_of(const VehicleStory& story, StoryKind kind) {
  int n = 0;
  for (const StoryEvent& e : story.events) n += e.kind == kind ? 1 : 0;
  return n;
}

}  // namespace

std::string story_node_name(const Network& network, const NodeNames& names, int node) {
  if (node < 0 || node >= network.node_count()) return "?";
  // As every output names nodes (sim/node_names.h): the file's ids, the number for n<index>.
  return names(node);
}

std::string story_node_set(const Network& network, const NodeNames& names,
                           const std::vector<int>& nodes) {
  std::string s = "{";
  for (size_t k = 0; k < nodes.size(); ++k) {
    s += (k ? ", " : "") + story_node_name(network, names, nodes[k]);
  }
  return s + "}";
}

std::string ordinal(int n) {
  const int tens = n % 100, ones = n % 10;
  const char* suffix = "th";
  if (tens < 11 || tens > 13) {
    if (ones == 1) suffix = "st";
    if (ones == 2) suffix = "nd";
    if (ones == 3) suffix = "rd";
  }
  return std::to_string(n) + suffix;
}

std::string story_clock(double t) { return "t = " + one_decimal(t) + " s"; }

std::vector<StoryCaption> story_captions(const VehicleStory& story, const TraceHeader& header,
                                         const NodeNames& names) {
  std::vector<StoryCaption> out;
  for (const StoryEvent& e : story.events) {
    out.push_back({e.t, story_clock(e.t) + "  " + event_text(e, header, names)});
  }
  return out;
}

std::string story_config_text(const Config& config) {
  return "Config " + std::to_string(config.id) + " \u00B7 " + config.name;
}

StoryCardText story_title_card(const TraceHeader& h, const NodeNames& names, int vehicle,
                               const LoopEpisode* episode) {
  StoryCardText card;
  card.title = "Vehicle " + std::to_string(vehicle) + " under " + story_config_text(h.config);
  const Network& g = h.network;
  if (episode && !episode->obstacles.empty()) {
    std::string between;
    for (size_t k = 0; k < episode->obstacles.size(); ++k) {
      const bool last = k + 1 == episode->obstacles.size();
      between += (k == 0 ? ""
                  : last ? " and "
                         : ", ") +
                 story_node_name(g, names, episode->obstacles[k]);
    }
    card.lines.push_back(
        (episode->oscillation() ? "loops between obstacles " : "loops at obstacle ") + between);
  }
  if (vehicle >= 0 && vehicle < h.vehicle_count()) {
    const VehicleSpec& v = h.scenario.vehicles[static_cast<size_t>(vehicle)];
    card.lines.push_back("from " + story_node_name(g, names, v.source) + " to " +
                         story_node_name(g, names, v.destination) + ", departing at " +
                         story_clock(v.depart_s));
  }
  const DrawInfo draw = draw_info(h);
  std::string scenario = std::to_string(h.vehicle_count()) + " vehicles \u00B7 " +
                         std::to_string(h.scenario.obstacles.size()) + " obstacles";
  if (!draw.pattern.empty()) scenario += " \u00B7 " + draw.pattern;
  scenario += " \u00B7 network " + (g.name().empty() ? std::string("(unnamed)") : g.name());
  card.lines.push_back(scenario);
  card.lines.push_back("seed " + std::to_string(h.seed) +
                       (draw.trial >= 0 ? " \u00B7 trial " + std::to_string(draw.trial) : ""));
  return card;
}

StoryOutcome story_outcome(const VehicleStory& story, double end_s, const LoopEpisode* episode) {
  StoryOutcome o;
  const double f = story.finish_s();
  o.arrived = f >= 0.0;
  o.arrived_s = o.arrived ? f : 0.0;
  o.end_s = end_s;
  o.cycles = episode ? episode->cycles : 0;
  return o;
}

std::string story_outcome_text(const StoryOutcome& o) {
  if (o.arrived) return "arrived at t = " + one_decimal(o.arrived_s) + " s";
  const std::string at = "t = " + seconds_text(o.end_s) + " s";
  if (o.cycles > 0) {
    return "still looping at " + at + " after " + std::to_string(o.cycles) +
           (o.cycles == 1 ? " cycle" : " cycles");
  }
  return "still on its way at " + at;
}

std::string story_saving_text(const StoryOutcome& o, const StoryOutcome& other,
                              const std::string& other_name) {
  if (!o.arrived) return "";
  if (other.arrived) {
    const double d = other.arrived_s - o.arrived_s;
    if (d > 0) return one_decimal(d) + " s sooner than " + other_name;
    if (d < 0) return one_decimal(-d) + " s later than " + other_name;
    return "as soon as " + other_name;
  }
  return "at least " + one_decimal(other.end_s - o.arrived_s) + " s sooner than " + other_name +
         " (" + story_outcome_text(other) + ")";
}

StoryCardText story_end_card(const TraceHeader& h, const VehicleStory& story,
                             const StoryOutcome& outcome) {
  StoryCardText card;
  card.title = "Vehicle " + std::to_string(story.vehicle) + " " + story_outcome_text(outcome);
  card.lines.push_back(story_config_text(h.config));
  const int blocked = count_of(story, StoryKind::kBlocked);
  const int reroutes = count_of(story, StoryKind::kReroute);
  card.lines.push_back(std::to_string(blocked) + (blocked == 1 ? " encounter" : " encounters") +
                       " \u00B7 " + std::to_string(reroutes) +
                       (reroutes == 1 ? " recalculation" : " recalculations"));
  return card;
}

}  // namespace loopscope
