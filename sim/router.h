#pragma once
// Shortest paths with node exclusion: the paper's Algorithm 1 without copying the graph.
// One Router per thread: it owns its heap and distance buffers and reuses them, so a
// query allocates nothing once the buffers have grown to the network's size.
//
// Two searches give the same answers, path for path and tie for tie:
//  - plain Dijkstra (no landmarks): the reference, and what small networks need;
//  - A* with landmark lower bounds (sim/landmarks.h), for city networks: it settles the
//    nodes towards the destination only. First a small Dijkstra search back from the
//    destination (with the query's exclusions) gives exact remaining times inside its ball
//    and its radius as a bound outside it, and proves most unreachable destinations (the
//    ball runs out) at once; then A* forward with the larger of those and the landmark
//    bounds. The bounds hold with any exclusion set, and ties are broken by Dijkstra's own
//    rule (below), so its paths are Dijkstra's. Both directions walk chains (a node with two
//    passable neighbours, so one way on: a road's bends and minor joins) to their far end at
//    once instead of settling each node, and offer a zone only when it is the query's end:
//    nearly half of Berlin-Center's nodes are walked so.
// Nodes the network marks "no through traffic" (sim/network.h) are never passed: a route
// may start or end at one, and both searches treat them alike.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "sim/landmarks.h"
#include "sim/network.h"

namespace loopscope {

class Router {
 public:
  // "network" (and "landmarks", when given) must outlive the Router. `landmarks` must have
  // been computed for this network; it is only read, so one serves every thread's Router.
  explicit Router(const Network& network, const Landmarks* landmarks = nullptr);

  // Shortest path from s to d avoiding the nodes in `excluded` (s and d are never
  // excluded: O' = O \ {s, d}). On success writes the node sequence s..d to *path and
  // returns true; returns false (path cleared) when d cannot be reached.
  // Ties: Dijkstra's heap is keyed by (distance, node index) and a node's predecessor
  // changes only on a strictly shorter distance, so of the nodes u with
  // dist(u) + travel(u, v) == dist(v), v's predecessor is the one first in (dist, index)
  // order. The A* search applies that rule explicitly and keeps going until every node that
  // could be such a u has been settled.
  bool shortest_path(int s, int d, std::span<const int> excluded, std::vector<int>* path);

  // Plain Dijkstra from s to every node with no exclusions: (*pred)[v] is v's predecessor on
  // its shortest path from s, -1 for s itself and kUnreached for nodes s cannot reach. The path
  // it gives to any d is shortest_path(s, d, {})'s, tie for tie: that search is this one
  // stopped when d is settled, and a settled node's predecessor never changes. Leaves
  // last_distance() and the settled count of this search.
  static constexpr int kUnreached = -2;
  void shortest_path_tree(int s, std::vector<int>* pred);

  // Free-flow time of the last path found (seconds).
  double last_distance() const { return last_distance_; }
  // Nodes settled by the last query (a node settled again after a shorter distance was
  // found counts again): what the landmarks save.
  int64_t last_settled() const { return last_settled_; }
  // Nodes the last A* query walked along chains instead of settling (router.cpp): two
  // neighbours, so each has one way on. Plain Dijkstra walks none.
  int64_t last_walked() const { return last_walked_; }
  bool uses_landmarks() const { return landmarks_ != nullptr; }
  size_t node_count() const { return static_cast<size_t>(network_.node_count()); }
  const Network& network() const { return network_; }
  const Landmarks* landmarks() const { return landmarks_; }

 private:
  struct HeapItem {
    double key;  // Dijkstra: the distance; A*: distance + lower bound
    double dist;
    int node;
  };
  static bool before(const HeapItem& a, const HeapItem& b) {
    return a.key < b.key || (a.key == b.key && a.node < b.node);
  }
  static void push(std::vector<HeapItem>& heap, HeapItem item);
  static HeapItem pop(std::vector<HeapItem>& heap);
  static double shrunk(double bound);
  void begin_query(int s, int d, std::span<const int> excluded);
  bool dijkstra(int s, int d);
  bool passable(int v) const;
  // A*: landmarks and bounds.
  struct NodeBounds {
    double to_d = 0.0;    // a lower bound on the time from v to d
    double from_s = 0.0;  // ... from s to v
  };
  void choose_landmarks(int s, int d);
  void end_times(int e, bool into_d, std::vector<double>* out) const;
  const NodeBounds& node_bounds(int v);
  void prefetch_bounds(int v) const;  // node_bounds(v)'s landmark rows, towards the cache
  double potential(int v);
  double lower_bound(int v);  // the forward search's; +infinity: v cannot reach d
  // A*: the two phases (router.cpp says how they fit).
  bool astar(int s, int d);
  bool search_both_ways(int s, int d);
  void start_second_phase();
  void settle_forward();
  void settle_backward();
  void drop_stale();
  void meet(int v);
  static std::vector<char> chain_flags(const Network& network, const ReverseArcs& reverse);
  bool walks(int v) const;
  bool offer_forward(int u, int v, double nd, bool walk);
  bool offer_backward(int u, double nd, bool walk);
  void relax_astar(int u);
  void write_path(int d, std::vector<int>* path) const;

  const Network& network_;
  const Landmarks* landmarks_;
  const std::vector<char>& no_through_;
  // Stamped buffers: an entry is valid only when its stamp equals the current query's,
  // which resets all of them in O(1) per query.
  std::vector<uint32_t> seen_stamp_;
  std::vector<uint32_t> excluded_stamp_;
  std::vector<uint32_t> settled_stamp_;
  std::vector<double> dist_;
  std::vector<int> pred_;
  std::vector<double> bound_;  // A*: the lower bound of a seen node
  std::vector<HeapItem> heap_, heap_spare_;
  // A*: the search back from the destination (towards s, bounded by landmarks too).
  std::vector<HeapItem> back_heap_;
  std::vector<uint32_t> back_settled_stamp_, back_seen_stamp_;
  std::vector<double> back_dist_;
  std::vector<double> back_bound_;      // its potential of a node it has seen
  std::vector<uint32_t> bounds_stamp_;  // node_bounds' cache
  std::vector<NodeBounds> bounds_;
  // Every node the search back has not settled has back_dist + back_bound >= this.
  double back_radius_ = 0.0;
  double meeting_ = 0.0;  // the shortest s-d length found where the searches met
  bool second_phase_ = false;
  int target_ = 0;
  // A*: the landmarks used for this query and the destination's times to and from them.
  std::vector<int> active_;
  // d_to_ and from_to_s_ are end_times' (a zone end's connectors').
  std::vector<double> from_to_d_, d_to_, from_to_s_, s_to_;
  uint32_t stamp_ = 0;
  int source_ = 0;
  double last_distance_ = 0.0;
  int64_t last_settled_ = 0;
  int64_t last_walked_ = 0;
  std::vector<char> chain_;  // A*: chain_flags
};

}  // namespace loopscope
