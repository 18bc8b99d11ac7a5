#include "sim/boundary_trips.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <thread>

#include "sim/landmarks.h"
#include "sim/shortest_times.h"

namespace loopscope {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

BoundaryTrips boundary_trips(const Network& g, const std::vector<int>& west,
                             const std::vector<int>& east, int threads) {
  const bool forward = west.size() <= east.size();
  const std::vector<int>& sources = forward ? west : east;
  const std::vector<int>& targets = forward ? east : west;
  ForwardArcs out_arcs;
  ReverseArcs in_arcs;
  if (forward) {
    out_arcs = forward_arcs(g);
  } else {
    in_arcs = reverse_arcs(g);
  }
  const CsrArcs arcs =
      forward ? out_arcs.view() : CsrArcs{in_arcs.first_in, in_arcs.tail, in_arcs.travel};
  std::vector<char> is_target(static_cast<size_t>(g.node_count()), 0);
  int distinct_targets = 0;
  for (int v : targets) {
    distinct_targets += is_target[v] == 0;
    is_target[v] = 1;
  }
  // times[i][k]: from sources[i] to targets[k] (forward), or to sources[i] from targets[k].
  std::vector<std::vector<double>> times(sources.size());
  std::atomic<size_t> next{0};
  const auto work = [&] {
    ShortestTimes search(g.node_count());
    for (size_t i = next++; i < sources.size(); i = next++) {
      search.run(arcs, sources[i], g.no_through_flags(), is_target, distinct_targets);
      times[i].resize(targets.size());
      for (size_t k = 0; k < targets.size(); ++k) times[i][k] = search.time(targets[k]);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();

  BoundaryTrips out;
  double sum = 0;
  for (size_t w = 0; w < west.size(); ++w) {
    for (size_t e = 0; e < east.size(); ++e) {
      if (west[w] == east[e]) continue;
      const double t = forward ? times[w][e] : times[e][w];
      if (t == kInf) {
        ++out.unreachable;
        continue;
      }
      out.min_s = out.pairs == 0 ? t : std::min(out.min_s, t);
      out.max_s = out.pairs == 0 ? t : std::max(out.max_s, t);
      sum += t;
      ++out.pairs;
    }
  }
  out.mean_s = out.pairs ? sum / out.pairs : 0.0;
  return out;
}

}  // namespace loopscope
