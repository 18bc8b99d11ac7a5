#include "sim/landmarks.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "sim/components.h"
#include "sim/shortest_times.h"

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

CsrArcs reversed(const ReverseArcs& r) { return CsrArcs{r.first_in, r.tail, r.travel}; }

}  // namespace

std::vector<double> free_flow_times(const Network& network, int source, bool reverse) {
  if (reverse) {
    const ReverseArcs r = reverse_arcs(network);
    return shortest_times(reversed(r), source, network.no_through_flags());
  }
  return shortest_times(forward_arcs(network).view(), source, network.no_through_flags());
}

Landmarks::Landmarks(const Network& network, int count) : node_count_(network.node_count()) {
  const int n = network.node_count();
  const std::vector<int> component = largest_component_nodes(network);
  count_ = std::min<int>(count, static_cast<int>(component.size()));
  from_.assign(static_cast<size_t>(n) * static_cast<size_t>(count_), kInf);
  to_.assign(from_.size(), kInf);
  if (count_ == 0) return;
  const ForwardArcs forward = forward_arcs(network);
  const CsrArcs f = forward.view();
  reverse_ = reverse_arcs(network);
  const CsrArcs r = reversed(reverse_);
  const std::vector<char>& no_through = network.no_through_flags();
  ShortestTimes out_search(n), back_search(n);
  const std::vector<double>& out = out_search.times();
  const std::vector<double>& back = back_search.times();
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
    out_search.run(f, seed, no_through);
    back_search.run(r, seed, no_through);
    for (int v : component) round_trip[v] = out[v] + back[v];
  }
  for (int k = 0; k < count_; ++k) {
    const int landmark = farthest();
    landmarks_.push_back(landmark);
    out_search.run(f, landmark, no_through);
    back_search.run(r, landmark, no_through);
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
