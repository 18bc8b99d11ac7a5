#include "sim/route_query.h"

#include <algorithm>

namespace loopscope {

void RouteQuery::begin(int start, int destination) {
  start_ = start;
  destination_ = destination;
  excluded_.clear();
  costs_.clear();
}

void RouteQuery::avoid(int node) {
  if (node != start_ && node != destination_) excluded_.push_back(node);
}

void RouteQuery::cost(int node, double cost_s) {
  if (node != start_ && node != destination_) costs_.push_back({node, cost_s});
}

void RouteQuery::finish() {
  if (!std::is_sorted(excluded_.begin(), excluded_.end())) {
    std::sort(excluded_.begin(), excluded_.end());
  }
  excluded_.erase(std::unique(excluded_.begin(), excluded_.end()), excluded_.end());
  if (costs_.empty()) return;
  // By node, the largest cost first, so unique() keeps it.
  std::sort(costs_.begin(), costs_.end(), [](const NodeCost& a, const NodeCost& b) {
    return a.node < b.node || (a.node == b.node && a.cost_s > b.cost_s);
  });
  costs_.erase(std::unique(costs_.begin(), costs_.end(),
                           [](const NodeCost& a, const NodeCost& b) { return a.node == b.node; }),
               costs_.end());
  std::erase_if(costs_, [&](const NodeCost& c) {
    return std::binary_search(excluded_.begin(), excluded_.end(), c.node);
  });
}

}  // namespace loopscope
