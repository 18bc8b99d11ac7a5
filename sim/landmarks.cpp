#include "sim/landmarks.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "sim/components.h"
#include "sim/rng.h"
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

namespace {

// Where landmarks may stand: the nodes that reach one another by routes (which pass no
// no-through node) and that may be passed themselves, since every bound joins at its
// landmark. Strong connectivity alone is not enough: in a TNTP set the zones join pockets of
// streets to the rest that no route may enter, and their times to a landmark there are
// infinite (farthest selection took them first and bounded nothing with them).
std::vector<int> landmark_candidates(const Network& network) {
  if (!network.has_no_through()) return largest_component_nodes(network);
  const std::vector<char> endpoints = trip_endpoint_flags(network);
  std::vector<int> nodes;
  for (int v = 0; v < network.node_count(); ++v) {
    if (endpoints[static_cast<size_t>(v)] && !network.no_through(v)) nodes.push_back(v);
  }
  return nodes;
}

// Avoid selection's search (Goldberg and Werneck): from a root r, the shortest-path tree, each
// node weighted by how far the landmarks so far fall short at it, weight(v) = d(r,v) -
// lower bound(r,v); a subtree's size is its weights' sum, or 0 when it holds a landmark. The
// next landmark is the leaf reached from the node of largest size by always taking the child
// of largest size: the end of the worst covered region. Ties go to the lowest index.
class AvoidSearch {
 public:
  explicit AvoidSearch(int node_count)
      : parent_(static_cast<size_t>(node_count)),
        size_(static_cast<size_t>(node_count)),
        covered_(static_cast<size_t>(node_count)),
        first_child_(static_cast<size_t>(node_count) + 1) {}

  // `times`: d(r,v) for every node (+infinity: unreached); `bound(v)`: the landmarks' lower
  // bound on d(r,v); `chosen`: the landmarks so far. -1 when every subtree holds a landmark.
  template <typename Bound>
  int leaf(const ReverseArcs& reverse, const std::vector<int>& component,
           const std::vector<char>& no_through, const std::vector<double>& times, int root,
           const std::vector<int>& chosen, const Bound& bound) {
    tree(reverse, component, no_through, times, root);
    for (int v : order_) {
      const bool passable = no_through.empty() || !no_through[static_cast<size_t>(v)];
      size_[v] = passable ? std::max(0.0, times[v] - bound(v)) : 0.0;
      covered_[v] = 0;
    }
    for (int l : chosen) covered_[l] = 1;
    for (auto it = order_.rbegin(); it != order_.rend(); ++it) {  // leaves first
      const int p = parent_[*it];
      if (p < 0) continue;
      size_[p] += size_[*it];
      covered_[p] = static_cast<char>(covered_[p] | covered_[*it]);
    }
    // From the node of largest size anywhere in the tree (the root's subtree holds every
    // landmark, so the search starts below it), down the largest children to a leaf.
    int v = -1;
    for (int u : order_) {
      if (covered_[u] || !(size_[u] > 0.0)) continue;
      if (v < 0 || size_[u] > size_[v] || (size_[u] == size_[v] && u < v)) v = u;
    }
    if (v < 0) return -1;
    for (;;) {
      int best = -1;
      for (int c = first_child_[v]; c < first_child_[v + 1]; ++c) {
        const int child = children_[static_cast<size_t>(c)];
        if (covered_[child] || !(size_[child] > 0.0)) continue;
        if (best < 0 || size_[child] > size_[best]) best = child;  // children ascend by index
      }
      if (best < 0) break;
      v = best;
    }
    // A landmark should be passable (bounds join at it): a zone leaf gives way to its parent.
    while (!no_through.empty() && no_through[static_cast<size_t>(v)] && parent_[v] >= 0) {
      v = parent_[v];
    }
    return v;
  }

 private:
  // The tree of `times`: a node's parent is the lowest-index in-neighbour on a shortest path
  // that comes before it in (time, index) order (zero-time arcs cannot make a cycle).
  void tree(const ReverseArcs& reverse, const std::vector<int>& component,
            const std::vector<char>& no_through, const std::vector<double>& times, int root) {
    order_.clear();
    for (int v : component) {
      if (times[v] != kInf) order_.push_back(v);
    }
    std::sort(order_.begin(), order_.end(),
              [&](int a, int b) { return times[a] < times[b] || (times[a] == times[b] && a < b); });
    std::fill(parent_.begin(), parent_.end(), -1);
    std::vector<int>& rank = rank_;
    rank.assign(parent_.size(), -1);
    for (size_t i = 0; i < order_.size(); ++i) rank[order_[i]] = static_cast<int>(i);
    for (int v : order_) {
      if (v == root) continue;
      for (int a = reverse.first_in[v]; a < reverse.first_in[v + 1]; ++a) {
        const int u = reverse.tail[a];
        const bool passable = no_through.empty() || !no_through[static_cast<size_t>(u)];
        if ((u != root && !passable) || rank[u] < 0 || rank[u] >= rank[v]) continue;
        if (times[u] + reverse.travel[a] != times[v]) continue;
        if (parent_[v] < 0 || u < parent_[v]) parent_[v] = u;
      }
    }
    std::fill(first_child_.begin(), first_child_.end(), 0);
    for (int v : order_) {
      if (parent_[v] >= 0) ++first_child_[parent_[v] + 1];
    }
    for (size_t v = 0; v + 1 < first_child_.size(); ++v) first_child_[v + 1] += first_child_[v];
    children_.assign(static_cast<size_t>(first_child_.back()), -1);
    std::vector<int> fill(first_child_.begin(), first_child_.end() - 1);
    for (int v = 0; v < static_cast<int>(parent_.size()); ++v) {  // ascending: children sorted
      if (parent_[v] >= 0 && rank[v] >= 0) children_[static_cast<size_t>(fill[parent_[v]]++)] = v;
    }
  }

  std::vector<int> order_;
  std::vector<int> parent_;
  std::vector<double> size_;
  std::vector<char> covered_;
  std::vector<int> first_child_;
  std::vector<int> children_;
  std::vector<int> rank_;  // a node's place in order_, -1 outside the tree
};

}  // namespace

Landmarks::Landmarks(const Network& network, int count, Selection selection)
    : node_count_(network.node_count()) {
  const int n = network.node_count();
  const std::vector<int> component = landmark_candidates(network);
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
  // first); a farthest landmark is the component's node where it is longest.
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
  // The lower bound on d(root, v) from the first k landmarks.
  const auto bound_from = [&](int root, int k) {
    return [this, root, k](int v) {
      double best = 0.0;
      for (int j = 0; j < k; ++j) {
        const double lr = from_[index(root, j)], lv = from_[index(v, j)];
        const double rl = to_[index(root, j)], vl = to_[index(v, j)];
        if (lr != kInf && lv != kInf) best = std::max(best, lv - lr);
        if (rl != kInf && vl != kInf) best = std::max(best, rl - vl);
      }
      return best;
    };
  };
  AvoidSearch avoid(n);
  Rng roots(0x4c414e44 /* "LAND" */);
  for (int k = 0; k < count_; ++k) {
    int landmark = farthest();
    if (selection == Selection::kFarthestThenAvoid && k >= (count_ + 1) / 2) {
      const int root = component[static_cast<size_t>(
          roots.uniform_int(0, static_cast<int>(component.size()) - 1))];
      out_search.run(f, root, no_through);
      const int leaf =
          avoid.leaf(reverse_, component, no_through, out, root, landmarks_, bound_from(root, k));
      if (leaf >= 0 && std::find(landmarks_.begin(), landmarks_.end(), leaf) == landmarks_.end()) {
        landmark = leaf;
      }
    }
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
