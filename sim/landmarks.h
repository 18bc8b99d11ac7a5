#pragma once
// Landmarks for A* search (ALT: A*, Landmarks, Triangle inequality; Goldberg and Harrelson):
// the free-flow times from and to a few well spread nodes, computed once per network and
// shared read-only by every thread's Router (sim/router.h).
//
// For a landmark L and any nodes v, t, the triangle inequality gives two lower bounds on the
// time from v to t: d(L,t) - d(L,v) and d(v,L) - d(t,L). Excluding nodes (all the simulator
// ever does to a query) only removes paths, so times only grow and the bounds stay valid.
// Times here respect no-through nodes (sim/network.h) as routes do: such a node ends a path
// but is never passed. A bound then needs its joining node (v, or t) to be passable, which
// the router checks (zone centroids with near-free connectors would otherwise make every
// bound near zero).
//
// Landmarks are chosen among the nodes trips are drawn between that may be passed (the
// largest strongly connected component without no-through nodes; sim/components.h,
// trip_endpoint_flags, with them), the first half by
// farthest selection, the rest by avoid selection (Goldberg and Werneck):
//  - farthest: the first is the node farthest (there and back) from that component's
//    lowest-index node, each next one the node whose round trip to the nearest chosen
//    landmark is longest. These spread along the network's edge.
//  - avoid: from a root drawn from a fixed-seed stream, the end of the shortest-path tree's
//    region where the landmarks so far bound worst (landmarks.cpp). These fill what the
//    edge leaves loose inside (on Berlin-Center and on a 320 x 320 grid, 6-7% fewer nodes
//    settled a query than with farthest selection alone).
// Ties go to the lowest index and the roots are drawn from a fixed seed, so the choice is a
// function of the network.

#include <cstdint>
#include <limits>
#include <vector>

#include "sim/network.h"

namespace loopscope {

// The arcs by head: the reversed graph as CSR arrays, for searches towards a node.
struct ReverseArcs {
  std::vector<int> first_in;  // node_count + 1: in-arcs of v are [first_in[v], first_in[v+1])
  std::vector<int> tail;
  std::vector<double> travel;
};
ReverseArcs reverse_arcs(const Network& network);

class Landmarks {
 public:
  // How many landmarks a network gets by default (fewer when it has fewer nodes): enough
  // for tight bounds on city networks at 32 times per node of memory.
  static constexpr int kDefaultCount = 16;

  // How they are chosen (above): the default, or farthest selection alone (for comparison).
  enum class Selection { kFarthestThenAvoid, kFarthest };

  Landmarks() = default;
  // Runs 2 * count Dijkstra searches over the whole network (no exclusions), and one more
  // per avoid landmark.
  explicit Landmarks(const Network& network, int count = kDefaultCount,
                     Selection selection = Selection::kFarthestThenAvoid);

  int count() const { return count_; }
  int node_count() const { return node_count_; }
  const std::vector<int>& nodes() const { return landmarks_; }
  // Free-flow time from landmark k to v, and from v to landmark k; +infinity when there is
  // no path.
  double from_landmark(int k, int v) const { return from_[index(v, k)]; }
  double to_landmark(int k, int v) const { return to_[index(v, k)]; }
  // All count() values of node v, landmark order: what a query reads per node.
  const double* from_row(int v) const { return from_.data() + index(v, 0); }
  const double* to_row(int v) const { return to_.data() + index(v, 0); }
  // The network's reversed arcs, kept for the router's search back from the destination.
  const ReverseArcs& reverse() const { return reverse_; }

 private:
  size_t index(int v, int k) const {
    return static_cast<size_t>(v) * static_cast<size_t>(count_) + static_cast<size_t>(k);
  }

  int count_ = 0;
  int node_count_ = 0;
  std::vector<int> landmarks_;
  std::vector<double> from_;  // node-major: node v's count_ values together
  std::vector<double> to_;
  ReverseArcs reverse_;
};

// Free-flow times from `source` to every node (+infinity where unreachable); along reversed
// arcs when `reverse` (times to `source`). Plain Dijkstra, no exclusions; no-through nodes
// are reached, never passed.
std::vector<double> free_flow_times(const Network& network, int source, bool reverse);

}  // namespace loopscope
