#include <gtest/gtest.h>

#include "sim/sweep/comparison.h"
#include "sim/sweep/findings.h"
#include "tests/sim/sweep/sweep_test_support.h"

namespace loopscope {
namespace {

// A synthetic table on which every finding holds: two vehicle counts, one obstacle count,
// both patterns. Config 4 is slow and loops; 5 and 6 are fast and loop-free.
FindingsData all_hold() {
  FindingsData d;
  for (int vehicles : {15, 55}) {
    for (Pattern p : {Pattern::kLeftRight, Pattern::kRandom}) {
      FindingsRow r{vehicles, 6, p, {}};
      const double load = vehicles / 15.0;
      //           travel      wait  recalc  repeats
      r.configs[0] = {20.0, 0.0, 0.0, 0.0};
      r.configs[1] = {36.0, 16.0, 0.0, 0.0};
      r.configs[2] = {35.0, 14.0, 2.8, 0.0};
      r.configs[3] = {90.0 * load, 60.0, 9.0, 3.0};
      r.configs[4] = {32.0, 9.0, 1.6, 0.0};
      r.configs[5] = {31.0, 7.0, 1.7, 0.01};
      d.rows.push_back(r);
    }
  }
  d.summary = d.rows[0].configs;
  return d;
}

const Finding& get(const std::vector<Finding>& findings, const std::string& id) {
  for (const Finding& f : findings) {
    if (f.id == id) return f;
  }
  throw std::runtime_error("no finding " + id);
}

TEST(SweepFindings, AllHoldOnDataBuiltToSatisfyThem) {
  const auto findings = check_paper_findings(all_hold());
  ASSERT_EQ(findings.size(), 12u);
  for (const Finding& f : findings) {
    EXPECT_EQ(f.verdict, Verdict::kHolds) << f.id << ": " << f.evidence;
    EXPECT_FALSE(f.claim.empty());
    EXPECT_FALSE(f.source.empty());
  }
}

TEST(SweepFindings, EachFailsWhenItsDataContradictsIt) {
  struct Case {
    const char* id;
    std::function<void(FindingsData*)> spoil;
    const char* evidence;  // part of the expected evidence
  };
  const std::vector<Case> cases = {
      {"F1", [](FindingsData* d) { d->rows[2].configs[1].travel_s = 500; },
       "fails in 1 of 4 rows: 55/6/LR (config 2 500.0 s > config 4 330.0 s)"},
      {"F2", [](FindingsData* d) { d->rows[1].configs[5].travel_s = 60; },
       "15/6/Rand (60.0 s vs 90.0 s, -33.3%)"},
      {"F3", [](FindingsData* d) { d->rows[0].configs[4].recalculations = 3.6; }, "config 5: 3.60"},
      {"F3", [](FindingsData* d) { d->rows[3].configs[5].recalculations = 0.4; }, "55/6/Rand"},
      {"F4", [](FindingsData* d) { d->rows[0].configs[3].recalculations = 3.4; }, "config 4: 3.40"},
      {"F4", [](FindingsData* d) { d->rows[0].configs[3].recalculations = 18.6; }, "18.60"},
      {"F5", [](FindingsData* d) { d->summary[2].travel_s = 30.0; }, "-16.7%"},
      {"F6", [](FindingsData* d) { d->summary[3].travel_s = 35.0; }, "config 4 35.00 s"},
      {"F7", [](FindingsData* d) { d->summary[5].travel_s = 60.0; }, "-33.3%"},
      {"F8", [](FindingsData* d) { d->summary[5].wait_s = 20.0; }, "wait +25.0%"},
      {"F9", [](FindingsData* d) { d->summary[4].travel_s = 40.0; }, "travel +11.1%"},
      {"F10", [](FindingsData* d) { d->summary[4].wait_s = 5.0; }, "least: config 5"},
      {"F11", [](FindingsData* d) { d->rows[3].configs[3].travel_s = 80; },
       "fails in 1 of 2 groups: 6 obstacles, Rand: 55 cars 80.0 s vs 15 cars 90.0 s"},
      {"F12", [](FindingsData* d) { d->summary[4].repeat_encounters = 0.5; }, "config 5 0.500"},
  };
  for (const Case& c : cases) {
    FindingsData d = all_hold();
    c.spoil(&d);
    const auto findings = check_paper_findings(d);
    const Finding& f = get(findings, c.id);
    EXPECT_EQ(f.verdict, Verdict::kDoesNotHold) << c.id << ": " << f.evidence;
    EXPECT_NE(f.evidence.find(c.evidence), std::string::npos) << c.id << ": " << f.evidence;
    // Spoiling one finding leaves unrelated ones alone.
    int failed = 0;
    for (const Finding& other : findings) failed += other.verdict == Verdict::kDoesNotHold;
    EXPECT_LE(failed, 3) << c.id;
  }
}

TEST(SweepFindings, MissingValuesAreNotTestable) {
  FindingsData d = all_hold();
  for (auto& row : d.rows) row.configs[3] = FindingsValues{};  // no Config 4
  d.summary[3] = FindingsValues{};
  const auto findings = check_paper_findings(d);
  for (const char* id : {"F1", "F2", "F4", "F6", "F7", "F11", "F12"}) {
    EXPECT_EQ(get(findings, id).verdict, Verdict::kNotTestable) << id;
  }
  EXPECT_EQ(get(findings, "F3").verdict, Verdict::kHolds);
  EXPECT_EQ(get(findings, "F5").verdict, Verdict::kHolds);
}

// The paper's own Table I does not support every sentence of its text: e.g. its Table I has
// Config 5 at 4 recalculations (15 cars, 20 obstacles, random) against "1-3".
TEST(SweepFindings, OnThePapersOwnNumbers) {
  const auto findings = check_paper_findings(findings_data(testing::paper_data()));
  EXPECT_EQ(get(findings, "F1").verdict, Verdict::kHolds);
  EXPECT_EQ(get(findings, "F2").verdict, Verdict::kHolds);
  EXPECT_EQ(get(findings, "F3").verdict, Verdict::kDoesNotHold);
  EXPECT_NE(get(findings, "F3").evidence.find("15/20/Rand"), std::string::npos);
  EXPECT_EQ(get(findings, "F4").verdict, Verdict::kDoesNotHold);   // 20 at 15/20/Rand
  EXPECT_EQ(get(findings, "F5").verdict, Verdict::kHolds);         // 36.79 vs 36.16
  EXPECT_EQ(get(findings, "F7").verdict, Verdict::kHolds);         // -69%
  EXPECT_EQ(get(findings, "F12").verdict, Verdict::kNotTestable);  // no repeat counts
}

}  // namespace
}  // namespace loopscope
