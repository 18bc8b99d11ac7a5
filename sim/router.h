#pragma once
// Dijkstra with node exclusion: the paper's Algorithm 1 without copying the graph.
// One Router per thread: it owns its heap and distance buffers and reuses them, so a
// query allocates nothing once the buffers have grown to the network's size.

#include <cstdint>
#include <span>
#include <vector>

#include "sim/network.h"

namespace loopscope {

class Router {
 public:
  // "network" must outlive the Router.
  explicit Router(const Network& network);

  // Shortest path from s to d avoiding the nodes in `excluded` (s and d are never
  // excluded: O' = O \ {s, d}). On success writes the node sequence s..d to *path and
  // returns true; returns false (path cleared) when d cannot be reached.
  // Ties: the heap is keyed by (distance, node index) and a node's predecessor changes
  // only on a strictly shorter distance, so the result is deterministic.
  bool shortest_path(int s, int d, std::span<const int> excluded, std::vector<int>* path);

  // Free-flow time of the last path found (seconds).
  double last_distance() const { return last_distance_; }

 private:
  struct HeapItem {
    double dist;
    int node;
  };
  static bool before(const HeapItem& a, const HeapItem& b) {
    return a.dist < b.dist || (a.dist == b.dist && a.node < b.node);
  }
  void push(HeapItem item);
  HeapItem pop();

  const Network& network_;
  // Stamped buffers: an entry is valid only when its stamp equals the current query's,
  // which resets all of them in O(1) per query.
  std::vector<uint32_t> seen_stamp_;
  std::vector<uint32_t> excluded_stamp_;
  std::vector<uint32_t> settled_stamp_;
  std::vector<double> dist_;
  std::vector<int> pred_;
  std::vector<HeapItem> heap_;
  uint32_t stamp_ = 0;
  double last_distance_ = 0.0;
};

}  // namespace loopscope
