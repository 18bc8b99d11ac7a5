#pragma once
// What one plan avoids: the paper's exclusion set O' (Algorithm 1: O \ {start, destination})
// and, beyond the paper, nodes that cost instead of being excluded (soft memory, partial
// obstacles: docs/model.md, "Beyond the paper"). The engine gathers the nodes (its memory, the
// obstacle at hand, its held-down nodes) and finish() puts them in the trace's order.

#include <span>
#include <vector>

#include "sim/cost_router.h"

namespace loopscope {

class RouteQuery {
 public:
  // Starts the query of a plan from `start` to `destination`.
  void begin(int start, int destination);
  // `node` is excluded (unless it is the start or the destination).
  void avoid(int node);
  // Entering `node` costs `cost_s` more (the largest of several; an excluded node stays
  // excluded).
  void cost(int node, double cost_s);
  // Ascending and distinct, the start and the destination removed, nothing both excluded and
  // costed. Call once, after the last avoid() and cost().
  void finish();

  std::span<const int> excluded() const { return excluded_; }
  std::span<const NodeCost> costs() const { return costs_; }
  bool has_costs() const { return !costs_.empty(); }
  void clear_costs() { costs_.clear(); }

 private:
  int start_ = -1, destination_ = -1;
  std::vector<int> excluded_;
  std::vector<NodeCost> costs_;
};

}  // namespace loopscope
