#include "sim/scenario.h"

#include <algorithm>

#include "sim/rng.h"

namespace loopscope {

const char* pattern_name(Pattern p) { return p == Pattern::kLeftRight ? "left-right" : "random"; }

bool parse_pattern(const std::string& text, Pattern* out) {
  if (text == "left-right") {
    *out = Pattern::kLeftRight;
  } else if (text == "random") {
    *out = Pattern::kRandom;
  } else {
    return false;
  }
  return true;
}

uint64_t cell_seed(uint64_t master_seed, const ScenarioSpec& spec, int trial) {
  return derive_seed(master_seed,
                     {static_cast<uint64_t>(spec.vehicles), static_cast<uint64_t>(spec.obstacles),
                      static_cast<uint64_t>(spec.pattern), static_cast<uint64_t>(trial)});
}

namespace {
std::vector<int> boundary(const Network& g, bool west) {
  std::vector<int> out;
  const double band = 0.05 * (g.max_x() - g.min_x());
  for (int v = 0; v < g.node_count(); ++v) {
    const double x = g.node(v).x;
    if (west ? x <= g.min_x() + band : x >= g.max_x() - band) out.push_back(v);
  }
  return out;
}

// Reachability rows computed on first use: the draw asks for few distinct sources.
class ReachCache {
 public:
  explicit ReachCache(const Network& g) : g_(g), rows_(g.node_count()) {}
  bool reaches(int s, int d) {
    std::vector<char>& row = rows_[s];
    if (row.empty()) {
      row.assign(g_.node_count(), 0);
      std::vector<int> stack{s};
      row[s] = 1;
      while (!stack.empty()) {
        const int u = stack.back();
        stack.pop_back();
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
  std::vector<std::vector<char>> rows_;
};

constexpr int kMaxDrawAttempts = 100;
constexpr int kMaxTripAttempts = 1000;
}  // namespace

std::vector<int> west_nodes(const Network& network) { return boundary(network, true); }
std::vector<int> east_nodes(const Network& network) { return boundary(network, false); }

Status generate_scenario(const Network& network, const ScenarioSpec& spec, uint64_t seed,
                         Scenario* out) {
  const int n = network.node_count();
  if (spec.vehicles < 1) return Status::InvalidArgument("vehicles must be at least 1");
  if (spec.obstacles < 0) return Status::InvalidArgument("obstacles must not be negative");
  if (!(spec.max_depart_s >= 0)) return Status::InvalidArgument("departure window must be >= 0 s");
  std::vector<int> sources, destinations;
  if (spec.pattern == Pattern::kLeftRight) {
    sources = west_nodes(network);
    destinations = east_nodes(network);
    if (sources.empty() || destinations.empty() || network.max_x() <= network.min_x()) {
      return Status::InvalidArgument("network '" + network.name() +
                           "' has no west/east boundary nodes for the left-right pattern");
    }
  } else {
    if (n < 2) return Status::InvalidArgument("the random pattern needs at least 2 nodes");
    for (int v = 0; v < n; ++v) sources.push_back(v);
    destinations = sources;
  }
  // Obstacles go on nodes that are no vehicle's source or destination: at least the
  // two endpoints of one trip are taken.
  if (spec.obstacles > n - 2) {
    return Status::InvalidArgument(std::to_string(spec.obstacles) + " obstacles cannot be placed on a " +
                         std::to_string(n) + "-node network (at most " +
                         std::to_string(std::max(0, n - 2)) + " nodes are free)");
  }

  Rng rng(seed);
  ReachCache reach(network);
  auto pick = [&](const std::vector<int>& from) {
    return from[static_cast<size_t>(rng.uniform_int(0, static_cast<int>(from.size()) - 1))];
  };
  // If the vehicles happen to use so many nodes that too few stay free for the
  // obstacles, the whole cell is drawn again from the same stream (deterministic).
  for (int attempt = 0; attempt < kMaxDrawAttempts; ++attempt) {
    Scenario s;
    s.vehicles.resize(spec.vehicles);
    std::vector<char> used(n, 0);
    for (VehicleSpec& v : s.vehicles) {
      int tries = 0;
      do {
        if (++tries > kMaxTripAttempts) {
          return Status::InvalidArgument("no source/destination pair with a route between them in '" +
                               network.name() + "'");
        }
        v.source = pick(sources);
        v.destination = pick(destinations);
      } while (v.source == v.destination || !reach.reaches(v.source, v.destination));
      v.depart_s = rng.uniform(0.0, spec.max_depart_s);
      used[v.source] = used[v.destination] = 1;
    }
    std::vector<int> free_nodes;
    for (int v = 0; v < n; ++v) {
      if (!used[v]) free_nodes.push_back(v);
    }
    if (static_cast<int>(free_nodes.size()) < spec.obstacles) continue;
    // Partial Fisher-Yates: the first k entries are a uniform k-subset in draw order.
    for (int k = 0; k < spec.obstacles; ++k) {
      const int j = rng.uniform_int(k, static_cast<int>(free_nodes.size()) - 1);
      std::swap(free_nodes[k], free_nodes[j]);
      s.obstacles.push_back({free_nodes[k], 0.0, std::numeric_limits<double>::infinity()});
    }
    *out = std::move(s);
    return Status::Ok();
  }
  return Status::InvalidArgument(std::to_string(spec.obstacles) + " obstacles do not fit beside " +
                       std::to_string(spec.vehicles) +
                       " vehicles' sources and destinations: too few free nodes");
}

}  // namespace loopscope
