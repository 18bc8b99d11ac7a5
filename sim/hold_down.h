#pragma once
// Hold-down, the RIP analogue (docs/model.md, "Hold-down"): a vehicle's own obstacle stays
// excluded from its plans for hold_down_s after it leaves it. Nothing is shared: it is loop
// prevention without memory of what others report.

#include <utility>
#include <vector>

namespace loopscope {

class HoldDown {
 public:
  void reset() { held_.clear(); }
  // `node` is held down until `until_s` (a later hold of the same node extends it).
  void hold(int node, double until_s);
  // Appends the nodes held down at t (t < until).
  void held_at(double t, std::vector<int>* out) const;

 private:
  std::vector<std::pair<int, double>> held_;  // node, until
};

}  // namespace loopscope
