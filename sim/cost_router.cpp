#include "sim/cost_router.h"

#include <algorithm>

namespace loopscope {

CostRouter::CostRouter(const Network& network)
    : network_(network),
      seen_stamp_(network.node_count(), 0),
      excluded_stamp_(network.node_count(), 0),
      settled_stamp_(network.node_count(), 0),
      cost_stamp_(network.node_count(), 0),
      dist_(network.node_count(), 0.0),
      cost_(network.node_count(), 0.0),
      pred_(network.node_count(), -1) {}

bool CostRouter::shortest_path(int s, int d, std::span<const int> excluded,
                               std::span<const NodeCost> costs, std::vector<int>* path) {
  path->clear();
  if (++stamp_ == 0) {  // wrapped: clear the stamps once every 2^32 queries
    for (auto* stamps : {&seen_stamp_, &excluded_stamp_, &settled_stamp_, &cost_stamp_}) {
      std::fill(stamps->begin(), stamps->end(), 0);
    }
    stamp_ = 1;
  }
  const uint32_t stamp = stamp_;
  for (int v : excluded) {
    if (v != s && v != d) excluded_stamp_[v] = stamp;
  }
  for (const NodeCost& c : costs) {
    cost_stamp_[c.node] = stamp;
    cost_[c.node] = c.cost_s;
  }
  // std::push_heap with `later` keeps the smallest (distance, node) on top.
  heap_.clear();
  seen_stamp_[s] = stamp;
  dist_[s] = 0.0;
  pred_[s] = -1;
  heap_.push_back({0.0, s});
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), later);
    const HeapItem item = heap_.back();
    heap_.pop_back();
    const int u = item.node;
    if (settled_stamp_[u] == stamp || item.dist > dist_[u]) continue;  // stale entry
    settled_stamp_[u] = stamp;
    if (u == d) break;
    for (int a = network_.first_out(u); a < network_.first_out(u + 1); ++a) {
      const int v = network_.head(a);
      if (excluded_stamp_[v] == stamp || settled_stamp_[v] == stamp) continue;
      const double extra = cost_stamp_[v] == stamp ? cost_[v] : 0.0;
      const double nd = item.dist + network_.travel(a) + extra;
      if (seen_stamp_[v] != stamp || nd < dist_[v]) {
        seen_stamp_[v] = stamp;
        dist_[v] = nd;
        pred_[v] = u;
        heap_.push_back({nd, v});
        std::push_heap(heap_.begin(), heap_.end(), later);
      }
    }
  }
  if (settled_stamp_[d] != stamp) return false;
  for (int v = d; v != -1; v = pred_[v]) path->push_back(v);
  std::reverse(path->begin(), path->end());
  return true;
}

}  // namespace loopscope
