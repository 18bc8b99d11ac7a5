#include "sim/boundary_trips.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <thread>
#include <utility>

#include "sim/landmarks.h"

namespace loopscope {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Single-source Dijkstra over a CSR, stopping once every target is settled; buffers reused.
class Searcher {
 public:
  Searcher(int n, const std::vector<int>& first, const std::vector<int>& other,
           const std::vector<double>& travel, const std::vector<char>& no_through)
      : first_(first),
        other_(other),
        travel_(travel),
        no_through_(no_through),
        dist_(static_cast<size_t>(n), kInf),
        done_(static_cast<size_t>(n), 0) {}

  // Times from `source` to each of `targets` (+infinity where unreachable).
  void run(int source, const std::vector<int>& targets, const std::vector<char>& is_target,
           std::vector<double>* out) {
    for (int v : touched_) {
      dist_[v] = kInf;
      done_[v] = 0;
    }
    touched_.clear();
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
    dist_[source] = 0.0;
    touched_.push_back(source);
    heap.push({0.0, source});
    size_t left = targets.size();
    while (!heap.empty() && left > 0) {
      const auto [d, u] = heap.top();
      heap.pop();
      if (done_[u] || d > dist_[u]) continue;
      done_[u] = 1;
      if (is_target[u]) --left;
      if (u != source && !no_through_.empty() && no_through_[u]) continue;
      for (int a = first_[u]; a < first_[u + 1]; ++a) {
        const int v = other_[a];
        const double nd = d + travel_[a];
        if (nd < dist_[v]) {
          if (dist_[v] == kInf) touched_.push_back(v);
          dist_[v] = nd;
          heap.push({nd, v});
        }
      }
    }
    out->resize(targets.size());
    for (size_t k = 0; k < targets.size(); ++k) (*out)[k] = dist_[targets[k]];
  }

 private:
  const std::vector<int>& first_;
  const std::vector<int>& other_;
  const std::vector<double>& travel_;
  const std::vector<char>& no_through_;
  std::vector<double> dist_;
  std::vector<char> done_;
  std::vector<int> touched_;
};

}  // namespace

BoundaryTrips boundary_trips(const Network& g, const std::vector<int>& west,
                             const std::vector<int>& east, int threads) {
  const bool forward = west.size() <= east.size();
  const std::vector<int>& sources = forward ? west : east;
  const std::vector<int>& targets = forward ? east : west;
  std::vector<int> first(static_cast<size_t>(g.node_count()) + 1), other;
  std::vector<double> travel;
  ReverseArcs reverse;
  if (forward) {
    for (int u = 0; u <= g.node_count(); ++u) first[u] = g.first_out(u);
    for (int a = 0; a < g.arc_count(); ++a) {
      other.push_back(g.head(a));
      travel.push_back(g.travel(a));
    }
  } else {
    reverse = reverse_arcs(g);
    first = reverse.first_in;
    other = reverse.tail;
    travel = reverse.travel;
  }
  std::vector<char> is_target(static_cast<size_t>(g.node_count()), 0);
  for (int v : targets) is_target[v] = 1;
  // times[i][k]: from sources[i] to targets[k] (forward), or to sources[i] from targets[k].
  std::vector<std::vector<double>> times(sources.size());
  std::atomic<size_t> next{0};
  const auto work = [&] {
    Searcher searcher(g.node_count(), first, other, travel, g.no_through_flags());
    for (size_t i = next++; i < sources.size(); i = next++) {
      searcher.run(sources[i], targets, is_target, &times[i]);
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
