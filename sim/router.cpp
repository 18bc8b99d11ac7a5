#include "sim/router.h"

#include <algorithm>

namespace loopscope {

Router::Router(const Network& network)
    : network_(network),
      seen_stamp_(network.node_count(), 0),
      excluded_stamp_(network.node_count(), 0),
      settled_stamp_(network.node_count(), 0),
      dist_(network.node_count(), 0.0),
      pred_(network.node_count(), -1) {
  heap_.reserve(network.arc_count() + 1);
}

void Router::push(HeapItem item) {
  heap_.push_back(item);
  size_t i = heap_.size() - 1;
  while (i > 0) {
    const size_t parent = (i - 1) / 2;
    if (!before(heap_[i], heap_[parent])) break;
    std::swap(heap_[i], heap_[parent]);
    i = parent;
  }
}

Router::HeapItem Router::pop() {
  const HeapItem top = heap_.front();
  heap_.front() = heap_.back();
  heap_.pop_back();
  const size_t n = heap_.size();
  size_t i = 0;
  for (;;) {
    const size_t l = 2 * i + 1;
    if (l >= n) break;
    size_t best = l;
    if (l + 1 < n && before(heap_[l + 1], heap_[l])) best = l + 1;
    if (!before(heap_[best], heap_[i])) break;
    std::swap(heap_[i], heap_[best]);
    i = best;
  }
  return top;
}

bool Router::shortest_path(int s, int d, std::span<const int> excluded, std::vector<int>* path) {
  path->clear();
  if (++stamp_ == 0) {  // wrapped: clear the stamps once every 2^32 queries
    std::fill(seen_stamp_.begin(), seen_stamp_.end(), 0);
    std::fill(excluded_stamp_.begin(), excluded_stamp_.end(), 0);
    std::fill(settled_stamp_.begin(), settled_stamp_.end(), 0);
    stamp_ = 1;
  }
  const uint32_t stamp = stamp_;
  for (int v : excluded) {
    if (v != s && v != d) excluded_stamp_[v] = stamp;
  }
  heap_.clear();
  seen_stamp_[s] = stamp;
  dist_[s] = 0.0;
  pred_[s] = -1;
  push({0.0, s});
  bool found = false;
  while (!heap_.empty()) {
    const HeapItem item = pop();
    const int u = item.node;
    if (settled_stamp_[u] == stamp || item.dist > dist_[u]) continue;  // stale entry
    settled_stamp_[u] = stamp;
    if (u == d) {
      found = true;
      break;
    }
    for (int a = network_.first_out(u); a < network_.first_out(u + 1); ++a) {
      const int v = network_.head(a);
      if (excluded_stamp_[v] == stamp || settled_stamp_[v] == stamp) continue;
      const double nd = item.dist + network_.travel(a);
      if (seen_stamp_[v] != stamp || nd < dist_[v]) {
        seen_stamp_[v] = stamp;
        dist_[v] = nd;
        pred_[v] = u;
        push({nd, v});
      }
    }
  }
  if (!found) return false;
  last_distance_ = dist_[d];
  for (int v = d; v != -1; v = pred_[v]) path->push_back(v);
  std::reverse(path->begin(), path->end());
  return true;
}

}  // namespace loopscope
