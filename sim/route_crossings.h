#pragma once
// Which vehicles' planned routes pass a node: what a report about that node asks of every
// receiver (docs/model.md, "Communication": a vehicle whose route crosses the reported node
// beyond its decision node recalculates). Asking each of 100,000 receivers to scan its route
// costs a route length per receiver per report; this index answers from the node's side.
//
// Only the nodes a report may name are indexed (the obstacles' and the false reports'), so it
// stays small. A vehicle's entries from an earlier route are left in place and skipped by a
// version number, and dropped when their node is next asked about.

#include <cstdint>
#include <span>
#include <vector>

namespace loopscope {

class RouteCrossings {
 public:
  // Forgets every route; `watched` (by node) says which nodes are indexed.
  void reset(int vehicles, std::vector<char> watched);

  bool watched(int node) const {
    return node >= 0 && static_cast<size_t>(node) < watched_.size() && watched_[node] != 0;
  }
  // Vehicle `vehicle`'s route is now `route` (its previous one no longer counts).
  void set_route(int vehicle, std::span<const int> route);
  // The vehicles whose current route passes the watched node `node`, ascending, once each.
  void vehicles_on(int node, std::vector<int>* out);

 private:
  struct Entry {
    int vehicle;
    uint32_t version;
  };
  std::vector<char> watched_;
  std::vector<uint32_t> version_;            // by vehicle: its route's version
  std::vector<std::vector<Entry>> on_node_;  // by node: who planned through it, and when
};

}  // namespace loopscope
