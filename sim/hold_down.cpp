#include "sim/hold_down.h"

#include <algorithm>

namespace loopscope {

void HoldDown::hold(int node, double until_s) {
  for (auto& [n, until] : held_) {
    if (n == node) {
      until = std::max(until, until_s);
      return;
    }
  }
  held_.emplace_back(node, until_s);
}

void HoldDown::held_at(double t, std::vector<int>* out) const {
  for (const auto& [node, until] : held_) {
    if (t < until) out->push_back(node);
  }
}

}  // namespace loopscope
