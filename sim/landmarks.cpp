#include "sim/landmarks.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <utility>

#include "sim/components.h"

namespace loopscope {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

ReverseArcs reverse_arcs(const Network& g) {
  ReverseArcs r;
  const int n = g.node_count();
  r.first_in.assign(static_cast<size_t>(n) + 1, 0);
  for (int u = 0; u < n; ++u) {
    for (int a = g.first_out(u); a < g.first_out(u + 1); ++a) ++r.first_in[g.head(a) + 1];
  }
  for (int v = 0; v < n; ++v) r.first_in[v + 1] += r.first_in[v];
  r.tail.resize(static_cast<size_t>(g.arc_count()));
  r.travel.resize(static_cast<size_t>(g.arc_count()));
  std::vector<int> fill(r.first_in.begin(), r.first_in.end() - 1);
  for (int u = 0; u < n; ++u) {
    for (int a = g.first_out(u); a < g.first_out(u + 1); ++a) {
      const int slot = fill[g.head(a)]++;
      r.tail[slot] = u;
      r.travel[slot] = g.travel(a);
    }
  }
  return r;
}

namespace {

// One Dijkstra over the CSR `first`/`other`/`travel` (forward or reversed arcs). A no-through
// node is reached but never passed, unless it is the source.
std::vector<double> dijkstra(int n, int source, const std::vector<int>& first,
                             const std::vector<int>& other, const std::vector<double>& travel,
                             const std::vector<char>& no_through) {
  std::vector<double> dist(static_cast<size_t>(n), kInf);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  dist[source] = 0.0;
  heap.push({0.0, source});
  while (!heap.empty()) {
    const auto [d, u] = heap.top();
    heap.pop();
    if (d > dist[u]) continue;
    if (u != source && !no_through.empty() && no_through[u]) continue;
    for (int a = first[u]; a < first[u + 1]; ++a) {
      const double nd = d + travel[a];
      if (nd < dist[other[a]]) {
        dist[other[a]] = nd;
        heap.push({nd, other[a]});
      }
    }
  }
  return dist;
}

struct ForwardArcs {
  std::vector<int> first_out, head;
  std::vector<double> travel;
};

ForwardArcs forward_arcs(const Network& g) {
  ForwardArcs f;
  f.first_out.resize(static_cast<size_t>(g.node_count()) + 1);
  for (int u = 0; u <= g.node_count(); ++u) f.first_out[u] = g.first_out(u);
  f.head.resize(static_cast<size_t>(g.arc_count()));
  f.travel.resize(static_cast<size_t>(g.arc_count()));
  for (int a = 0; a < g.arc_count(); ++a) {
    f.head[a] = g.head(a);
    f.travel[a] = g.travel(a);
  }
  return f;
}

}  // namespace

std::vector<double> free_flow_times(const Network& network, int source, bool reverse) {
  if (reverse) {
    const ReverseArcs r = reverse_arcs(network);
    return dijkstra(network.node_count(), source, r.first_in, r.tail, r.travel,
                    network.no_through_flags());
  }
  const ForwardArcs f = forward_arcs(network);
  return dijkstra(network.node_count(), source, f.first_out, f.head, f.travel,
                  network.no_through_flags());
}

Landmarks::Landmarks(const Network& network, int count) : node_count_(network.node_count()) {
  const int n = network.node_count();
  const std::vector<int> component = largest_component_nodes(network);
  count_ = std::min<int>(count, static_cast<int>(component.size()));
  from_.assign(static_cast<size_t>(n) * static_cast<size_t>(count_), kInf);
  to_.assign(from_.size(), kInf);
  if (count_ == 0) return;
  const ForwardArcs f = forward_arcs(network);
  reverse_ = reverse_arcs(network);
  const ReverseArcs& r = reverse_;
  const std::vector<char>& no_through = network.no_through_flags();
  // round_trip[v]: the round trip from v to its nearest chosen landmark (to the seed at
  // first); the next landmark is the component's node where it is longest.
  std::vector<double> round_trip(static_cast<size_t>(n), kInf);
  const auto farthest = [&] {
    int best = component.front();
    for (int v : component) {
      if (round_trip[v] > round_trip[best]) best = v;
    }
    return best;
  };
  {
    const int seed = component.front();
    const std::vector<double> out = dijkstra(n, seed, f.first_out, f.head, f.travel, no_through);
    const std::vector<double> back = dijkstra(n, seed, r.first_in, r.tail, r.travel, no_through);
    for (int v : component) round_trip[v] = out[v] + back[v];
  }
  for (int k = 0; k < count_; ++k) {
    const int landmark = farthest();
    landmarks_.push_back(landmark);
    const std::vector<double> out =
        dijkstra(n, landmark, f.first_out, f.head, f.travel, no_through);
    const std::vector<double> back =
        dijkstra(n, landmark, r.first_in, r.tail, r.travel, no_through);
    for (int v = 0; v < n; ++v) {
      from_[index(v, k)] = out[v];
      to_[index(v, k)] = back[v];
    }
    for (int v : component) {
      round_trip[v] = k == 0 ? out[v] + back[v] : std::min(round_trip[v], out[v] + back[v]);
    }
  }
}

}  // namespace loopscope
