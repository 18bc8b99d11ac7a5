#include "sim/network.h"

#include "sim/base/input_limits.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>
#include <unordered_set>
#include <utility>

namespace loopscope {

Network::Network(std::string name, std::vector<Node> nodes, std::vector<Arc> arcs,
                 NetworkExtras extras)
    : name_(std::move(name)),
      nodes_(std::move(nodes)),
      arcs_(std::move(arcs)),
      extras_(std::move(extras)) {
  const int n = node_count();
  first_out_.assign(n + 1, 0);
  for (const Arc& a : arcs_) ++first_out_[a.from + 1];
  for (int u = 0; u < n; ++u) first_out_[u + 1] += first_out_[u];
  head_.resize(arcs_.size());
  travel_.resize(arcs_.size());
  std::vector<int> fill(first_out_.begin(), first_out_.end() - 1);
  if (has_arc_lengths()) arc_of_slot_.resize(arcs_.size());
  for (size_t i = 0; i < arcs_.size(); ++i) {  // stable: input order kept within a tail node
    const Arc& a = arcs_[i];
    const int slot = fill[a.from]++;
    head_[slot] = a.to;
    travel_[slot] = a.travel_s;
    if (has_arc_lengths()) arc_of_slot_[slot] = static_cast<int>(i);
  }
  if (n > 0) {
    min_x_ = max_x_ = nodes_[0].x;
    min_y_ = max_y_ = nodes_[0].y;
    for (const Node& v : nodes_) {
      min_x_ = std::min(min_x_, v.x);
      max_x_ = std::max(max_x_, v.x);
      min_y_ = std::min(min_y_, v.y);
      max_y_ = std::max(max_y_, v.y);
    }
  }
}

double Network::arc_travel_s(int u, int v) const {
  double best = -1.0;
  for (int a = first_out_[u]; a < first_out_[u + 1]; ++a) {
    if (head_[a] == v && (best < 0 || travel_[a] < best)) best = travel_[a];
  }
  return best;
}

namespace {
// The CSR slot of the fastest arc u->v (the first of equally fast ones), or -1.
int fastest_slot(const std::vector<int>& first_out, const std::vector<int>& head,
                 const std::vector<double>& travel, int u, int v) {
  int best = -1;
  for (int a = first_out[u]; a < first_out[u + 1]; ++a) {
    if (head[a] == v && (best < 0 || travel[a] < travel[best])) best = a;
  }
  return best;
}
}  // namespace

double Network::distance_m(int u, int v) const {
  if (has_arc_lengths()) {
    int slot = fastest_slot(first_out_, head_, travel_, u, v);
    if (slot < 0) slot = fastest_slot(first_out_, head_, travel_, v, u);
    if (slot >= 0) return arc_length_m(arc_of_slot_[slot]);
  }
  return std::hypot(nodes_[u].x - nodes_[v].x, nodes_[u].y - nodes_[v].y);
}

double Network::arc_length_m(int arc) const {
  if (!extras_.arc_length_m.empty()) return extras_.arc_length_m[static_cast<size_t>(arc)];
  const Arc& a = arcs_[arc];
  const std::span<const ShapePoint> via = arc_via(arc);
  if (via.empty()) {
    return std::hypot(nodes_[a.from].x - nodes_[a.to].x, nodes_[a.from].y - nodes_[a.to].y);
  }
  double length = 0.0;
  double x = nodes_[a.from].x, y = nodes_[a.from].y;
  for (const ShapePoint& p : via) {
    length += std::hypot(p.x - x, p.y - y);
    x = p.x;
    y = p.y;
  }
  return length + std::hypot(nodes_[a.to].x - x, nodes_[a.to].y - y);
}

std::span<const ShapePoint> Network::arc_via(int arc) const {
  if (extras_.arc_via.empty()) return {};
  return extras_.arc_via[static_cast<size_t>(arc)];
}

int Network::two_way_segment_count() const {
  std::unordered_set<uint64_t> directed;
  for (const Arc& a : arcs_) {
    directed.insert((static_cast<uint64_t>(a.from) << 32) | static_cast<uint32_t>(a.to));
  }
  int count = 0;
  for (uint64_t key : directed) {
    const uint32_t from = static_cast<uint32_t>(key >> 32);
    const uint32_t to = static_cast<uint32_t>(key);
    if (from < to && directed.count((static_cast<uint64_t>(to) << 32) | from)) ++count;
  }
  return count;
}

Status check_network(const std::vector<Node>& nodes, const std::vector<Arc>& arcs,
                     const std::string& where) {
  const std::string prefix = where.empty() ? "" : where + ": ";
  if (nodes.empty()) return Status::Corrupt(prefix + "empty graph: no nodes");
  if (nodes.size() > static_cast<size_t>(limits::kMaxNodes)) {
    return Status::LimitExceeded(prefix + std::to_string(nodes.size()) + " nodes (limit " +
                                 std::to_string(limits::kMaxNodes) + ")");
  }
  if (static_cast<int64_t>(arcs.size()) > limits::kMaxArcs) {
    return Status::LimitExceeded(prefix + std::to_string(arcs.size()) + " arcs (limit " +
                                 std::to_string(limits::kMaxArcs) + ")");
  }
  std::unordered_set<std::string_view> ids;  // views of the nodes' own ids: no copies
  ids.reserve(nodes.size());
  for (size_t i = 0; i < nodes.size(); ++i) {
    const Node& v = nodes[i];
    if (!ids.insert(v.id).second) {
      return Status::Corrupt(prefix + "duplicate node id '" + v.id + "' (node " +
                             std::to_string(i) + ")");
    }
    if (!std::isfinite(v.x) || !std::isfinite(v.y)) {
      return Status::Corrupt(prefix + "node '" + v.id + "': coordinate x/y is not a finite number");
    }
    if (std::fabs(v.x) > limits::kMaxCoordinate || std::fabs(v.y) > limits::kMaxCoordinate) {
      return Status::LimitExceeded(
          prefix + "node '" + v.id + "': coordinate x/y is too large (limit " +
          std::to_string(static_cast<int64_t>(limits::kMaxCoordinate)) + ")");
    }
  }
  const int n = static_cast<int>(nodes.size());
  for (size_t i = 0; i < arcs.size(); ++i) {
    const Arc& a = arcs[i];
    const std::string name = "arc " + std::to_string(i);
    if (a.from < 0 || a.from >= n || a.to < 0 || a.to >= n) {
      return Status::Corrupt(prefix + name + ": endpoint out of range (" + std::to_string(a.from) +
                             " -> " + std::to_string(a.to) + ", " + std::to_string(n) + " nodes)");
    }
    if (!std::isfinite(a.travel_s) || !(a.travel_s > 0)) {
      return Status::Corrupt(prefix + name + " (" + nodes[a.from].id + " -> " + nodes[a.to].id +
                             "): travel time must be a finite number > 0");
    }
    if (a.travel_s > limits::kMaxSeconds) {
      return Status::Corrupt(prefix + name + " (" + nodes[a.from].id + " -> " + nodes[a.to].id +
                             "): travel time is too large (limit " +
                             std::to_string(static_cast<int64_t>(limits::kMaxSeconds)) + " s)");
    }
  }
  return Status::Ok();
}

Status check_network_extras(const NetworkExtras& extras, size_t node_count, size_t arc_count,
                            const std::string& where) {
  const std::string prefix = where.empty() ? "" : where + ": ";
  if (!extras.arc_via.empty() && extras.arc_via.size() != arc_count) {
    return Status::Corrupt(prefix + "arc shapes: " + std::to_string(extras.arc_via.size()) +
                           " lists for " + std::to_string(arc_count) + " arcs");
  }
  if (!extras.arc_length_m.empty() && extras.arc_length_m.size() != arc_count) {
    return Status::Corrupt(prefix + "arc lengths: " + std::to_string(extras.arc_length_m.size()) +
                           " for " + std::to_string(arc_count) + " arcs");
  }
  for (size_t i = 0; i < extras.arc_length_m.size(); ++i) {
    const double m = extras.arc_length_m[i];
    if (!std::isfinite(m) || m < 0 || m > limits::kMaxCoordinate) {
      return Status::Corrupt(prefix + "arc " + std::to_string(i) +
                             ": length must be a finite number >= 0 within the limit");
    }
  }
  if (!extras.no_through.empty() && extras.no_through.size() != node_count) {
    return Status::Corrupt(prefix +
                           "no-through flags: " + std::to_string(extras.no_through.size()) +
                           " for " + std::to_string(node_count) + " nodes");
  }
  for (size_t i = 0; i < extras.demand.size(); ++i) {
    const OdWeight& w = extras.demand[i];
    const auto out_of_range = [&](int v) { return v < 0 || static_cast<size_t>(v) >= node_count; };
    if (out_of_range(w.source) || out_of_range(w.destination) || !std::isfinite(w.flow) ||
        !(w.flow > 0)) {
      return Status::Corrupt(prefix + "demand pair " + std::to_string(i) +
                             ": nodes must index into the network and the flow be finite, > 0");
    }
  }
  for (size_t i = 0; i < extras.arc_via.size(); ++i) {
    for (const ShapePoint& p : extras.arc_via[i]) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || std::fabs(p.x) > limits::kMaxCoordinate ||
          std::fabs(p.y) > limits::kMaxCoordinate) {
        return Status::Corrupt(prefix + "arc " + std::to_string(i) +
                               ": a shape point is not a finite coordinate within the limit");
      }
    }
  }
  return Status::Ok();
}

namespace {
std::vector<char> reach_from(const Network& g, int from, bool reverse) {
  const int n = g.node_count();
  std::vector<std::vector<int>> rev;
  if (reverse) {
    rev.resize(n);
    for (const Arc& a : g.arcs()) rev[a.to].push_back(a.from);
  }
  std::vector<char> seen(n, 0);
  std::vector<int> stack{from};
  seen[from] = 1;
  while (!stack.empty()) {
    const int u = stack.back();
    stack.pop_back();
    auto visit = [&](int v) {
      if (!seen[v]) {
        seen[v] = 1;
        stack.push_back(v);
      }
    };
    if (reverse) {
      for (int v : rev[u]) visit(v);
    } else {
      for (int a = g.first_out(u); a < g.first_out(u + 1); ++a) visit(g.head(a));
    }
  }
  return seen;
}
}  // namespace

bool reachable(const Network& network, int from, int to) {
  return reach_from(network, from, false)[to] != 0;
}

bool strongly_connected(const Network& network) {
  if (network.node_count() == 0) return false;
  auto fwd = reach_from(network, 0, false);
  auto bwd = reach_from(network, 0, true);
  return std::all_of(fwd.begin(), fwd.end(), [](char c) { return c; }) &&
         std::all_of(bwd.begin(), bwd.end(), [](char c) { return c; });
}

}  // namespace loopscope
