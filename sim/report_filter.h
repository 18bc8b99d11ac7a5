#pragma once
// Whom one receiver believes (docs/model.md, "False reports and trust"): every report (the
// paper), a node only once enough distinct vehicles reported it (consensus), or nothing more
// from a vehicle whose report it saw refuted (reputation). One per vehicle.

#include <vector>

#include "sim/mechanisms.h"

namespace loopscope {

class ReportFilter {
 public:
  enum class Verdict : uint8_t { kAccept, kPending, kDistrusted };

  void reset();
  // A report of `node` whose first sender was `origin`. `known`: the receiver already holds
  // the node (it believes it, so the report only refreshes it).
  Verdict judge(const TrustRules& rules, int node, int origin, bool known);
  // Reports first sent by `vehicle` are refused from now on (reputation).
  void distrust(int vehicle);
  bool distrusts(int vehicle) const;

 private:
  struct Pending {
    int node;
    std::vector<int> reporters;  // distinct, in the order heard
  };
  std::vector<Pending> pending_;
  std::vector<int> distrusted_;  // ascending
};

}  // namespace loopscope
