#include "sim/components.h"

#include <algorithm>

namespace loopscope {

namespace {

// The state of one iterative Tarjan run; see strongly_connected_components. With
// `through_only`, arcs from or to a no-through node are not followed (trip_endpoint_flags).
class Tarjan {
 public:
  explicit Tarjan(const Network& g, bool through_only = false)
      : g_(g),
        through_only_(through_only && g.has_no_through()),
        index_(static_cast<size_t>(g.node_count()), -1),
        low_(static_cast<size_t>(g.node_count()), 0),
        on_stack_(static_cast<size_t>(g.node_count()), 0) {
    out_.of_node.assign(static_cast<size_t>(g.node_count()), -1);
  }

  Components Run() {
    for (int v = 0; v < g_.node_count(); ++v) {
      if (index_[v] < 0) Visit(v);
    }
    for (int c = 0; c < out_.count(); ++c) {
      if (out_.largest < 0 || out_.sizes[c] > out_.sizes[out_.largest]) out_.largest = c;
    }
    return std::move(out_);
  }

 private:
  struct Frame {
    int node;
    int next_arc;
  };

  void Open(int v) {
    index_[v] = low_[v] = next_index_++;
    stack_.push_back(v);
    on_stack_[v] = 1;
    calls_.push_back({v, g_.first_out(v)});
  }

  void Visit(int root) {
    Open(root);
    while (!calls_.empty()) {
      Frame& f = calls_.back();
      const int v = f.node;
      if (f.next_arc < g_.first_out(v + 1)) {
        const int w = g_.head(f.next_arc++);
        if (through_only_ && (g_.no_through(v) || g_.no_through(w))) continue;
        if (index_[w] < 0) {
          Open(w);  // invalidates f
        } else if (on_stack_[w]) {
          low_[v] = std::min(low_[v], index_[w]);
        }
        continue;
      }
      calls_.pop_back();
      if (!calls_.empty()) low_[calls_.back().node] = std::min(low_[calls_.back().node], low_[v]);
      if (low_[v] == index_[v]) Close(v);
    }
  }

  // v is the root of a component: everything above it on the stack belongs to it.
  void Close(int v) {
    const int c = out_.count();
    int size = 0;
    for (;;) {
      const int w = stack_.back();
      stack_.pop_back();
      on_stack_[w] = 0;
      out_.of_node[w] = c;
      ++size;
      if (w == v) break;
    }
    out_.sizes.push_back(size);
  }

  const Network& g_;
  const bool through_only_;
  std::vector<int> index_, low_;
  std::vector<char> on_stack_;
  std::vector<int> stack_;
  std::vector<Frame> calls_;
  int next_index_ = 0;
  Components out_;
};

}  // namespace

Components strongly_connected_components(const Network& network) { return Tarjan(network).Run(); }

std::vector<int> largest_component_nodes(const Network& network) {
  const Components c = strongly_connected_components(network);
  std::vector<int> nodes;
  if (c.largest < 0) return nodes;
  nodes.reserve(static_cast<size_t>(c.sizes[c.largest]));
  for (int v = 0; v < network.node_count(); ++v) {
    if (c.of_node[v] == c.largest) nodes.push_back(v);
  }
  return nodes;
}

std::vector<char> trip_endpoint_flags(const Network& network) {
  const int n = network.node_count();
  std::vector<char> inside(static_cast<size_t>(n), 0);
  if (!network.has_no_through()) {
    for (int v : largest_component_nodes(network)) inside[static_cast<size_t>(v)] = 1;
    return inside;
  }
  // The through nodes' graph: arcs between through nodes only; each no-through node is then a
  // component of its own and never the largest but in a network of no-through nodes only.
  const Components c = Tarjan(network, /*through_only=*/true).Run();
  if (c.largest < 0 || c.sizes[static_cast<size_t>(c.largest)] < 1) return inside;
  const auto in_core = [&](int v) {
    return !network.no_through(v) && c.of_node[static_cast<size_t>(v)] == c.largest;
  };
  std::vector<char> into(static_cast<size_t>(n), 0), from(static_cast<size_t>(n), 0);
  for (const Arc& a : network.arcs()) {
    if (in_core(a.to)) into[static_cast<size_t>(a.from)] = 1;
    if (in_core(a.from)) from[static_cast<size_t>(a.to)] = 1;
  }
  for (int v = 0; v < n; ++v) {
    const auto k = static_cast<size_t>(v);
    inside[k] = in_core(v) || (network.no_through(v) && into[k] && from[k]);
  }
  return inside;
}

}  // namespace loopscope
