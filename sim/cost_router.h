#pragma once
// Dijkstra with node exclusion and node costs: entering node v costs its arc's travel time
// plus cost(v). What a plan runs when some remembered nodes are costs rather than walls (soft
// memory, partial obstacles: docs/model.md, "Beyond the paper"). Plans without costs go to
// the plain Router (sim/router.h) through its cache; this one has the same tie rule, so with
// no costs it finds the same paths. One per thread: it owns and reuses its buffers.

#include <cstdint>
#include <span>
#include <vector>

#include "sim/network.h"

namespace loopscope {

struct NodeCost {
  int node = -1;
  double cost_s = 0.0;  // >= 0
  bool operator==(const NodeCost&) const = default;
};

class CostRouter {
 public:
  // "network" must outlive the router.
  explicit CostRouter(const Network& network);

  // Shortest path from s to d avoiding `excluded` (s and d never are) with `costs` added on
  // entering their nodes (the cost of d counts too; that of s does not). As
  // Router::shortest_path: heap keyed by (distance, node index), a predecessor changes only
  // on a strictly shorter distance. On success writes s..d to *path.
  bool shortest_path(int s, int d, std::span<const int> excluded, std::span<const NodeCost> costs,
                     std::vector<int>* path);

 private:
  struct HeapItem {
    double dist;
    int node;
  };
  static bool later(const HeapItem& a, const HeapItem& b) {
    return a.dist > b.dist || (a.dist == b.dist && a.node > b.node);
  }

  const Network& network_;
  std::vector<uint32_t> seen_stamp_, excluded_stamp_, settled_stamp_, cost_stamp_;
  std::vector<double> dist_, cost_;
  std::vector<int> pred_;
  std::vector<HeapItem> heap_;
  uint32_t stamp_ = 0;
};

}  // namespace loopscope
