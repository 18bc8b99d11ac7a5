#pragma once
// paper-comparison.md: our values beside the paper's for every cell of Table I and Table II,
// and the paper's findings checked on the paper's own numbers and on ours.

#include <string>

#include "sim/sweep/findings.h"
#include "sim/sweep/paper_data.h"
#include "sim/sweep/tables.h"

namespace loopscope {

// What the report says about the run that produced the tables.
struct SweepDescription {
  uint64_t seed = 1;
  std::string network;  // e.g. "paper86 (86 nodes, 322 arcs)"
};

FindingsData findings_data(const SweepTables& tables);
FindingsData findings_data(const PaperData& paper);

std::string paper_comparison_md(const SweepTables& tables, const PaperData& paper,
                                const SweepDescription& description);

}  // namespace loopscope
