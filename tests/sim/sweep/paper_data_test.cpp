#include <gtest/gtest.h>

#include "sim/sweep/paper_data.h"
#include "tests/sim/sweep/sweep_test_support.h"

namespace loopscope {
namespace {

TEST(SweepPaperData, TypedTablesHaveThePapersShape) {
  const PaperData& p = testing::paper_data();
  ASSERT_EQ(p.table1.size(), 12u);
  // The paper's columns are No Obs, Obs, Comm, OMM, Self, Self+OMM: Self is Config 4 and OMM
  // Config 5. Its first row: 51.6 s under Self, 27.6 s under OMM.
  const PaperRow* r = p.find(15, 6, Pattern::kLeftRight);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->configs[3].travel_s, 51.6);
  EXPECT_EQ(r->configs[3].recalculations, 4);
  EXPECT_EQ(r->configs[4].travel_s, 27.6);
  EXPECT_EQ(r->configs[0].wait_s, 0.0);
  ASSERT_NE(p.find(55, 20, Pattern::kRandom), nullptr);
  EXPECT_EQ(p.find(55, 20, Pattern::kRandom)->configs[3].travel_s, 148.3);
  EXPECT_EQ(p.find(70, 20, Pattern::kRandom), nullptr);
  EXPECT_EQ(p.table2[3].travel_s, 104.99);
  EXPECT_EQ(p.table2[4].wait_s, 9.43);
  // Config 1 waits nowhere; Config 2 never recalculates.
  for (const PaperRow& row : p.table1) {
    EXPECT_EQ(row.configs[0].wait_s, 0.0);
    EXPECT_EQ(row.configs[1].recalculations, 0.0);
  }
}

TEST(SweepPaperData, BadTablesAreRefusedNamingLineAndField) {
  PaperData d;
  const std::string header = "vehicles,obstacles,pattern,config,travel_s,wait_s,recalculations\n";
  Status s = parse_paper_table1(header + "15,6,left-right,7,1,2,3\n", "t1.csv", &d);
  EXPECT_EQ(s.message(), "t1.csv:2: field 'config': 7 is not 1..6");
  s = parse_paper_table1("# source\n" + header + "15,6,left-right,1,x,2,3\n", "t1.csv", &d);
  EXPECT_EQ(s.message(), "t1.csv:3: field 'travel_s': 'x' is not a number");
  s = parse_paper_table1(header + "15,6,left-right,1,1,2,3\n", "t1.csv", &d);
  EXPECT_NE(s.message().find("lacks config 2"), std::string::npos) << s.message();
  s = parse_paper_table2("config,travel_s\n1,2\n", "t2.csv", &d);
  EXPECT_NE(s.message().find("t2.csv: the header must be"), std::string::npos);
}

}  // namespace
}  // namespace loopscope
