#include "sim/report_filter.h"

#include <algorithm>

namespace loopscope {

void ReportFilter::reset() {
  pending_.clear();
  distrusted_.clear();
}

ReportFilter::Verdict ReportFilter::judge(const TrustRules& rules, int node, int origin,
                                          bool known) {
  if (rules.defence == TrustDefence::kReputation && distrusts(origin)) return Verdict::kDistrusted;
  const int needed = rules.reporters_per_window();
  if (known || needed <= 1) return Verdict::kAccept;
  auto it = std::find_if(pending_.begin(), pending_.end(),
                         [&](const Pending& p) { return p.node == node; });
  if (it == pending_.end()) {
    pending_.push_back({node, {}});
    it = pending_.end() - 1;
  }
  if (std::find(it->reporters.begin(), it->reporters.end(), origin) == it->reporters.end()) {
    it->reporters.push_back(origin);
  }
  if (static_cast<int>(it->reporters.size()) < needed) return Verdict::kPending;
  pending_.erase(it);
  return Verdict::kAccept;
}

void ReportFilter::distrust(int vehicle) {
  auto it = std::lower_bound(distrusted_.begin(), distrusted_.end(), vehicle);
  if (it == distrusted_.end() || *it != vehicle) distrusted_.insert(it, vehicle);
}

bool ReportFilter::distrusts(int vehicle) const {
  return std::binary_search(distrusted_.begin(), distrusted_.end(), vehicle);
}

}  // namespace loopscope
