#pragma once
// The paper's findings as checks that hold or fail on a table of results: ours, or the paper's
// own (so a reader sees which claims even the paper's numbers support). Each check states the
// claim, where the paper makes it, and the numbers behind the verdict. docs/sweep.md lists them.

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "sim/scenario.h"

namespace loopscope {

// Per-vehicle means; NaN where a value is not available (a configuration that was not run, a
// metric the paper does not report).
struct FindingsValues {
  double travel_s = std::numeric_limits<double>::quiet_NaN();
  double wait_s = std::numeric_limits<double>::quiet_NaN();
  double recalculations = std::numeric_limits<double>::quiet_NaN();
  double repeat_encounters = std::numeric_limits<double>::quiet_NaN();
};

// One Table I row: a (vehicles, obstacles, pattern) condition.
struct FindingsRow {
  int vehicles = 0;
  int obstacles = 0;
  Pattern pattern = Pattern::kLeftRight;
  std::array<FindingsValues, 6> configs;  // [id - 1]
};

struct FindingsData {
  std::vector<FindingsRow> rows;
  std::array<FindingsValues, 6> summary;  // Table II: over all conditions, [id - 1]
};

enum class Verdict { kHolds, kDoesNotHold, kNotTestable };
const char* verdict_name(Verdict v);  // "holds", "does not hold", "not testable"

struct Finding {
  std::string id;      // "F1".. (stable: docs/sweep.md refers to them)
  std::string claim;   // what the paper says, as a checkable statement
  std::string source;  // where the paper says it
  Verdict verdict = Verdict::kNotTestable;
  std::string evidence;  // the numbers behind the verdict
};

std::vector<Finding> check_paper_findings(const FindingsData& data);

}  // namespace loopscope
