#include "sim/scenario.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <utility>

#include "sim/components.h"
#include "sim/od_demand.h"
#include "sim/rng.h"

namespace loopscope {

const char* pattern_name(Pattern p) {
  switch (p) {
    case Pattern::kLeftRight:
      return "left-right";
    case Pattern::kRandom:
      return "random";
    case Pattern::kOd:
      return "od";
  }
  return "?";
}

bool parse_pattern(const std::string& text, Pattern* out) {
  for (Pattern p : {Pattern::kLeftRight, Pattern::kRandom, Pattern::kOd}) {
    if (text == pattern_name(p)) {
      *out = p;
      return true;
    }
  }
  return false;
}

uint64_t cell_seed(uint64_t master_seed, const ScenarioSpec& spec, int trial) {
  return derive_seed(master_seed,
                     {static_cast<uint64_t>(spec.vehicles), static_cast<uint64_t>(spec.obstacles),
                      static_cast<uint64_t>(spec.pattern), static_cast<uint64_t>(trial)});
}

const char* window_duration_name(WindowDuration d) {
  switch (d) {
    case WindowDuration::kWholeRun:
      return "whole-run";
    case WindowDuration::kFixed:
      return "fixed";
    case WindowDuration::kUniform:
      return "uniform";
    case WindowDuration::kExponential:
      return "exponential";
  }
  return "?";
}

bool parse_window_duration(const std::string& text, WindowDuration* out) {
  for (WindowDuration d : {WindowDuration::kWholeRun, WindowDuration::kFixed,
                           WindowDuration::kUniform, WindowDuration::kExponential}) {
    if (text == window_duration_name(d)) {
      *out = d;
      return true;
    }
  }
  return false;
}

namespace {
std::vector<int> boundary(const Network& g, bool west, double fraction) {
  std::vector<int> out;
  const double band = fraction * (g.max_x() - g.min_x());
  for (int v = 0; v < g.node_count(); ++v) {
    const double x = g.node(v).x;
    if (west ? x <= g.min_x() + band : x >= g.max_x() - band) out.push_back(v);
  }
  return out;
}

// Whether a route joins s to d: nodes of one strongly connected component reach each other (all
// of them, in a strongly connected network); otherwise a row computed on first use, for few
// sources. With no-through nodes a route may end at one but never pass it, so only the rows
// answer, and they do not go on from such a node.
class ReachCache {
 public:
  explicit ReachCache(const Network& g) : g_(g), rows_(g.node_count()) {}
  bool reaches(int s, int d) {
    if (!g_.has_no_through()) {
      if (components_.of_node.empty()) components_ = strongly_connected_components(g_);
      if (components_.of_node[s] == components_.of_node[d]) return true;
    }
    std::vector<char>& row = rows_[s];
    if (row.empty()) {
      row.assign(g_.node_count(), 0);
      std::vector<int> stack{s};
      row[s] = 1;
      while (!stack.empty()) {
        const int u = stack.back();
        stack.pop_back();
        if (u != s && g_.no_through(u)) continue;
        for (int a = g_.first_out(u); a < g_.first_out(u + 1); ++a) {
          if (!row[g_.head(a)]) {
            row[g_.head(a)] = 1;
            stack.push_back(g_.head(a));
          }
        }
      }
    }
    return row[d] != 0;
  }

 private:
  const Network& g_;
  Components components_;
  std::vector<std::vector<char>> rows_;
};

constexpr int kMaxDrawAttempts = 100;
constexpr int kMaxTripAttempts = 1000;
}  // namespace

std::vector<int> west_nodes(const Network& network, double fraction) {
  return boundary(network, true, fraction);
}
std::vector<int> east_nodes(const Network& network, double fraction) {
  return boundary(network, false, fraction);
}

namespace {

// The trip pattern's source and destination candidates (the od pattern draws pairs instead:
// draw_trips).
Status endpoint_candidates(const Network& network, const ScenarioSpec& spec,
                           std::vector<int>* sources, std::vector<int>* destinations) {
  const int n = network.node_count();
  if (spec.pattern == Pattern::kOd) return Status::Ok();
  if (spec.pattern == Pattern::kLeftRight) {
    *sources = west_nodes(network, spec.boundary_fraction);
    *destinations = east_nodes(network, spec.boundary_fraction);
    if (sources->empty() || destinations->empty() || network.max_x() <= network.min_x()) {
      return Status::InvalidArgument(
          "network '" + network.name() +
          "' has no west/east boundary nodes for the left-right pattern");
    }
    return Status::Ok();
  }
  if (n < 2) return Status::InvalidArgument("the random pattern needs at least 2 nodes");
  sources->clear();
  for (int v = 0; v < n; ++v) sources->push_back(v);
  *destinations = *sources;
  return Status::Ok();
}

// The streams of what the paper does not draw, each its own so that none moves another.
enum Stream : uint64_t {
  kWindowStream = 1,
  kSeverityStream,
  kAdoptionStream,
  kAttackerStream,
  kFalseReportStream,
  kChannelStream,
};

// When each obstacle window opens and closes (docs/model.md, "Obstacle windows").
void draw_windows(const ObstacleWindowSpec& w, uint64_t seed,
                  std::vector<ObstacleSpec>* obstacles) {
  if (w.paper()) return;
  Rng rng(derive_seed(seed, {kWindowStream}));
  auto between = [&](double lo, double hi) { return lo < hi ? rng.uniform(lo, hi) : lo; };
  for (ObstacleSpec& o : *obstacles) {
    o.appear_s = between(w.appear_min_s, w.appear_max_s);
    switch (w.duration) {
      case WindowDuration::kWholeRun:
        o.clear_s = std::numeric_limits<double>::infinity();
        break;
      case WindowDuration::kFixed:
        o.clear_s = o.appear_s + w.duration_s;
        break;
      case WindowDuration::kUniform:
        o.clear_s = o.appear_s + between(w.duration_min_s, w.duration_max_s);
        break;
      case WindowDuration::kExponential:
        o.clear_s = o.appear_s - w.duration_s * std::log(1.0 - rng.uniform01());
        break;
    }
  }
}

// Coupled draws: item k gets its own uniform u_k whatever the fraction, and is chosen iff
// u_k < fraction, so a larger fraction chooses a superset (smooth, paired curves).
template <typename Item, typename Choose>
void coupled(std::vector<Item>* items, uint64_t seed, Stream stream, double fraction,
             Choose choose) {
  Rng rng(derive_seed(seed, {stream}));
  for (Item& item : *items) choose(item, rng.uniform01() < fraction);
}

// Each attacker's reports, from a stream of its own: nodes that hold no obstacle and are no
// vehicle's source or destination, at times uniform in [0, report_window_s].
void draw_false_reports(const Network& network, const ScenarioSpec& spec, uint64_t seed,
                        Scenario* s) {
  std::vector<char> taken(static_cast<size_t>(network.node_count()), 0);
  for (const VehicleSpec& v : s->vehicles) taken[v.source] = taken[v.destination] = 1;
  for (const ObstacleSpec& o : s->obstacles) taken[o.node] = 1;
  std::vector<int> open;
  for (int v = 0; v < network.node_count(); ++v) {
    if (!taken[v]) open.push_back(v);
  }
  if (open.empty()) return;
  for (size_t i = 0; i < s->vehicles.size(); ++i) {
    if (!s->vehicles[i].attacker) continue;
    Rng rng(derive_seed(seed, {kFalseReportStream, static_cast<uint64_t>(i)}));
    for (int r = 0; r < spec.false_reports; ++r) {
      const int node =
          open[static_cast<size_t>(rng.uniform_int(0, static_cast<int>(open.size()) - 1))];
      const double t = spec.report_window_s > 0 ? rng.uniform(0.0, spec.report_window_s) : 0.0;
      s->false_reports.push_back({static_cast<int>(i), node, t});
    }
  }
  std::stable_sort(s->false_reports.begin(), s->false_reports.end(),
                   [](const FalseReport& a, const FalseReport& b) { return a.t < b.t; });
}

// Everything beyond the paper's draw.
void draw_beyond_the_paper(const Network& network, const ScenarioSpec& spec, uint64_t seed,
                           Scenario* s) {
  draw_windows(spec.windows, seed, &s->obstacles);
  if (spec.partial_fraction > 0) {
    coupled(&s->obstacles, seed, kSeverityStream, spec.partial_fraction,
            [&](ObstacleSpec& o, bool partial) { o.severity = partial ? spec.severity : 1.0; });
  }
  if (spec.adoption < 1.0) {
    coupled(&s->vehicles, seed, kAdoptionStream, spec.adoption,
            [&](VehicleSpec& v, bool adopts) { v.config = adopts ? 0 : spec.fallback_config; });
  }
  if (spec.attackers > 0) {
    coupled(&s->vehicles, seed, kAttackerStream, spec.attackers,
            [](VehicleSpec& v, bool attacks) { v.attacker = attacks; });
    draw_false_reports(network, spec, seed, s);
  }
  s->channel_seed = derive_seed(seed, {kChannelStream});
}

// The vehicles' trips: sources and destinations drawn from the candidates until a route joins
// them (the paper's patterns), or pairs drawn from the network's demand (od).
class TripDraw {
 public:
  TripDraw(const Network& network, const ScenarioSpec& spec, std::vector<int> sources,
           std::vector<int> destinations)
      : network_(network),
        spec_(spec),
        sources_(std::move(sources)),
        destinations_(std::move(destinations)),
        reach_(network) {}

  // `endpoint`: the network's trip_endpoint_flags, with the od pattern.
  Status prepare(std::span<const char> endpoint) {
    if (spec_.pattern != Pattern::kOd) return Status::Ok();
    if (network_.demand().empty()) {
      return Status::InvalidArgument("network '" + network_.name() +
                                     "' has no demand table for the od pattern (a TNTP set's "
                                     "X_trips.tntp beside its X_net.tntp)");
    }
    return OdDemand::create(network_, network_.demand(), endpoint, &demand_);
  }

  Status draw(Rng* rng, std::vector<VehicleSpec>* out) {
    if (spec_.pattern == Pattern::kOd) {
      *out = draw_od_vehicles(demand_, spec_.vehicles, spec_.max_depart_s, rng);
      return Status::Ok();
    }
    auto pick = [&](const std::vector<int>& from) {
      return from[static_cast<size_t>(rng->uniform_int(0, static_cast<int>(from.size()) - 1))];
    };
    out->assign(static_cast<size_t>(spec_.vehicles), VehicleSpec{});
    for (VehicleSpec& v : *out) {
      int tries = 0;
      do {
        if (++tries > kMaxTripAttempts) {
          return Status::InvalidArgument(
              "no source/destination pair with a route between them in '" + network_.name() + "'");
        }
        v.source = pick(sources_);
        v.destination = pick(destinations_);
      } while (v.source == v.destination || !reach_.reaches(v.source, v.destination));
      v.depart_s = rng->uniform(0.0, spec_.max_depart_s);
    }
    return Status::Ok();
  }

 private:
  const Network& network_;
  const ScenarioSpec& spec_;
  std::vector<int> sources_, destinations_;
  ReachCache reach_;
  OdDemand demand_;
};

// Where obstacles may stand (before the trips' endpoints are taken out): any node a route can
// pass. With the od pattern only the trips' own component, the rest of a city being out of
// every route's way (`endpoint`: the network's trip_endpoint_flags, with the od pattern).
std::vector<char> obstacle_sites(const Network& network, const ScenarioSpec& spec,
                                 std::span<const char> endpoint) {
  std::vector<char> site = spec.pattern == Pattern::kOd
                               ? std::vector<char>(endpoint.begin(), endpoint.end())
                               : std::vector<char>(static_cast<size_t>(network.node_count()), 1);
  for (int v = 0; v < network.node_count(); ++v) {
    if (network.no_through(v)) site[static_cast<size_t>(v)] = 0;
  }
  return site;
}

}  // namespace

Status generate_scenario(const Network& network, const ScenarioSpec& spec, uint64_t seed,
                         Scenario* out) {
  const int n = network.node_count();
  if (spec.vehicles < 1) return Status::InvalidArgument("vehicles must be at least 1");
  if (spec.obstacles < 0) return Status::InvalidArgument("obstacles must not be negative");
  if (!(spec.max_depart_s >= 0)) return Status::InvalidArgument("departure window must be >= 0 s");
  std::vector<int> sources, destinations;
  if (Status s = endpoint_candidates(network, spec, &sources, &destinations); !s.ok()) return s;
  // Obstacles go on nodes that are no vehicle's source or destination: at least the
  // two endpoints of one trip are taken.
  if (spec.obstacles > n - 2) {
    return Status::InvalidArgument(
        std::to_string(spec.obstacles) + " obstacles cannot be placed on a " + std::to_string(n) +
        "-node network (at most " + std::to_string(std::max(0, n - 2)) + " nodes are free)");
  }

  Rng rng(seed);
  TripDraw trips(network, spec, std::move(sources), std::move(destinations));
  // Computed once: the od pattern's demand and its obstacle sites both read it.
  const std::vector<char> endpoint =
      spec.pattern == Pattern::kOd ? trip_endpoint_flags(network) : std::vector<char>();
  if (Status s = trips.prepare(endpoint); !s.ok()) return s;
  const std::vector<char> obstacle_site = obstacle_sites(network, spec, endpoint);
  // If the vehicles happen to use so many nodes that too few stay free for the
  // obstacles, the whole cell is drawn again from the same stream (deterministic).
  for (int attempt = 0; attempt < kMaxDrawAttempts; ++attempt) {
    Scenario s;
    if (Status st = trips.draw(&rng, &s.vehicles); !st.ok()) return st;
    std::vector<char> used(n, 0);
    for (const VehicleSpec& v : s.vehicles) used[v.source] = used[v.destination] = 1;
    std::vector<int> free_nodes;
    for (int v = 0; v < n; ++v) {
      if (!used[v] && obstacle_site[v]) free_nodes.push_back(v);
    }
    if (static_cast<int>(free_nodes.size()) < spec.obstacles) continue;
    // Partial Fisher-Yates: the first k entries are a uniform k-subset in draw order.
    for (int k = 0; k < spec.obstacles; ++k) {
      const int j = rng.uniform_int(k, static_cast<int>(free_nodes.size()) - 1);
      std::swap(free_nodes[k], free_nodes[j]);
      s.obstacles.push_back({free_nodes[k], 0.0, std::numeric_limits<double>::infinity()});
    }
    draw_beyond_the_paper(network, spec, seed, &s);
    *out = std::move(s);
    return Status::Ok();
  }
  return Status::InvalidArgument(std::to_string(spec.obstacles) + " obstacles do not fit beside " +
                                 std::to_string(spec.vehicles) +
                                 " vehicles' sources and destinations: too few free nodes");
}

}  // namespace loopscope
