#pragma once
// The paper's published numbers, typed in from the paper (Saifullah and Palmer) into assets/paper/:
//   table1.csv  the appendix's Table I: vehicles,obstacles,pattern,config,travel_s,wait_s,
//               recalculations (72 rows; its columns No Obs, Obs, Comm, OMM, Self, Self+OMM
//               are configs 1, 2, 3, 5, 4, 6);
//   table2.csv  the summary table: config,travel_s,wait_s,recalculations (6 rows).
// Lines starting with '#' say where the numbers come from.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "sim/scenario.h"
#include "sim/base/status.h"

namespace loopscope {

struct PaperValues {
  double travel_s = 0.0;
  double wait_s = 0.0;
  double recalculations = 0.0;
};

struct PaperRow {
  int vehicles = 0;
  int obstacles = 0;
  Pattern pattern = Pattern::kLeftRight;
  std::array<PaperValues, 6> configs;  // [id - 1]
};

struct PaperData {
  std::vector<PaperRow> table1;         // in file order
  std::array<PaperValues, 6> table2{};  // [id - 1]

  const PaperRow* find(int vehicles, int obstacles, Pattern pattern) const;
};

// Every row of table1 must list all six configurations once; table2 all six.
Status parse_paper_table1(std::string_view text, const std::string& name, PaperData* out);
Status parse_paper_table2(std::string_view text, const std::string& name, PaperData* out);
// Reads <dir>/table1.csv and <dir>/table2.csv.
Status load_paper_data(const std::string& dir, PaperData* out);

}  // namespace loopscope
