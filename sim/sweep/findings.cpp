#include "sim/sweep/findings.h"

#include <cmath>
#include <string>
#include <vector>

#include "sim/base/csv.h"

namespace loopscope {

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::kHolds:
      return "holds";
    case Verdict::kDoesNotHold:
      return "does not hold";
    case Verdict::kNotTestable:
      return "not testable";
  }
  return "?";
}

namespace {

const FindingsValues& cfg(const FindingsRow& r, int id) {
  return r.configs[static_cast<size_t>(id - 1)];
}
const FindingsValues& sum(const FindingsData& d, int id) {
  return d.summary[static_cast<size_t>(id - 1)];
}

std::string row_name(const FindingsRow& r) {
  return std::to_string(r.vehicles) + "/" + std::to_string(r.obstacles) + "/" +
         (r.pattern == Pattern::kLeftRight ? "LR" : "Rand");
}

std::string num(double v, int decimals = 1) { return fixed_number(v, decimals); }
std::string pct(double p) {
  const std::string t = fixed_number(p, 1);
  return (p > 0 ? "+" : "") + t + "%";
}
double change(double value, double baseline) { return (value - baseline) / baseline * 100.0; }

// A per-row check: `test` returns whether the row passes and writes a short note. NaN inputs
// make a row untestable; a finding with no testable row is not testable.
using RowTest = bool (*)(const FindingsRow&, bool* testable, std::string* note);

Finding per_row(const FindingsData& d, std::string id, std::string claim, std::string source,
                RowTest test) {
  Finding f{std::move(id), std::move(claim), std::move(source), Verdict::kNotTestable, ""};
  int tested = 0;
  std::vector<std::string> failures;
  for (const FindingsRow& r : d.rows) {
    bool testable = true;
    std::string note;
    const bool ok = test(r, &testable, &note);
    if (!testable) continue;
    ++tested;
    if (!ok) failures.push_back(row_name(r) + " (" + note + ")");
  }
  if (tested == 0) {
    f.evidence = "no row has the values this needs";
    return f;
  }
  f.verdict = failures.empty() ? Verdict::kHolds : Verdict::kDoesNotHold;
  if (failures.empty()) {
    f.evidence = "holds in all " + std::to_string(tested) + " rows";
  } else {
    f.evidence =
        "fails in " + std::to_string(failures.size()) + " of " + std::to_string(tested) + " rows: ";
    constexpr size_t kShown = 4;
    for (size_t k = 0; k < failures.size() && k < kShown; ++k) {
      f.evidence += (k ? "; " : "") + failures[k];
    }
    if (failures.size() > kShown) f.evidence += "; ...";
  }
  return f;
}

bool any_nan(std::initializer_list<double> values) {
  for (double v : values) {
    if (std::isnan(v)) return true;
  }
  return false;
}

// Recalculations as Table I prints them: rounded to an integer.
bool rounded_within(double r, int lo, int hi) {
  const double k = std::round(r);
  return k >= lo && k <= hi;
}

// The tests, one function each; the table below gives each its id, claim and source.

bool f1_config4_slowest(const FindingsRow& r, bool* testable, std::string* note) {
  const double t4 = cfg(r, 4).travel_s;
  int worst = 4;
  for (int id = 1; id <= 6; ++id) {
    if (std::isnan(cfg(r, id).travel_s)) *testable = false;
    if (cfg(r, id).travel_s > cfg(r, worst).travel_s) worst = id;
  }
  *note = "config " + std::to_string(worst) + " " + num(cfg(r, worst).travel_s) + " s > config 4 " +
          num(t4) + " s";
  return worst == 4;
}

bool f2_config6_beats_4_by_40(const FindingsRow& r, bool* testable, std::string* note) {
  const double t4 = cfg(r, 4).travel_s, t6 = cfg(r, 6).travel_s;
  if (any_nan({t4, t6}) || t4 <= 0) *testable = false;
  const double c = change(t6, t4);
  *note = num(t6) + " s vs " + num(t4) + " s, " + pct(c);
  return c <= -40.0;
}

bool f3_memory_recalculates_1_to_3(const FindingsRow& r, bool* testable, std::string* note) {
  const double r5 = cfg(r, 5).recalculations, r6 = cfg(r, 6).recalculations;
  if (any_nan({r5, r6})) *testable = false;
  *note = "config 5: " + num(r5, 2) + ", config 6: " + num(r6, 2);
  return rounded_within(r5, 1, 3) && rounded_within(r6, 1, 3);
}

bool f4_config4_recalculates_4_to_18(const FindingsRow& r, bool* testable, std::string* note) {
  const double r4 = cfg(r, 4).recalculations;
  if (std::isnan(r4)) *testable = false;
  *note = "config 4: " + num(r4, 2);
  return rounded_within(r4, 4, 18);
}

// What a summary check needs, whether it holds, and the numbers behind that.
struct SummaryVerdict {
  std::vector<double> needed;
  bool holds = false;
  std::string evidence;
};

SummaryVerdict f5_comm_alone_within_10(const FindingsData& d) {
  const double t2 = sum(d, 2).travel_s, t3 = sum(d, 3).travel_s;
  const double c = change(t3, t2);
  return {{t2, t3},
          std::abs(c) <= 10.0,
          "config 3 " + num(t3, 2) + " s vs config 2 " + num(t2, 2) + " s, " + pct(c)};
}

SummaryVerdict f6_config4_slower_than_2(const FindingsData& d) {
  const double t2 = sum(d, 2).travel_s, t4 = sum(d, 4).travel_s;
  return {{t2, t4},
          t4 > t2,
          "config 4 " + num(t4, 2) + " s vs config 2 " + num(t2, 2) + " s, " + pct(change(t4, t2))};
}

SummaryVerdict f7_config6_beats_4_overall(const FindingsData& d) {
  const double t4 = sum(d, 4).travel_s, t6 = sum(d, 6).travel_s;
  const double c = change(t6, t4);
  return {{t4, t6},
          c <= -40.0,
          "config 6 " + num(t6, 2) + " s vs config 4 " + num(t4, 2) + " s, " + pct(c)};
}

SummaryVerdict travels_and_waits_less_than_2(const FindingsData& d, int id) {
  const FindingsValues &a = sum(d, id), &b = sum(d, 2);
  return {{a.travel_s, a.wait_s, b.travel_s, b.wait_s},
          a.travel_s < b.travel_s && a.wait_s < b.wait_s,
          "travel " + pct(change(a.travel_s, b.travel_s)) + ", wait " +
              pct(change(a.wait_s, b.wait_s))};
}
SummaryVerdict f8_config6_below_2(const FindingsData& d) {
  return travels_and_waits_less_than_2(d, 6);
}
SummaryVerdict f9_config5_below_2(const FindingsData& d) {
  return travels_and_waits_less_than_2(d, 5);
}

SummaryVerdict f10_config6_waits_least(const FindingsData& d) {
  int least = 2, second = 3;
  for (int id = 3; id <= 6; ++id) {
    if (sum(d, id).wait_s < sum(d, least).wait_s) {
      second = least;
      least = id;
    } else if (sum(d, id).wait_s < sum(d, second).wait_s) {
      second = id;
    }
  }
  return {
      {sum(d, 2).wait_s, sum(d, 3).wait_s, sum(d, 4).wait_s, sum(d, 5).wait_s, sum(d, 6).wait_s},
      least == 6,
      "least: config " + std::to_string(least) + " " + num(sum(d, least).wait_s, 2) +
          " s, then config " + std::to_string(second) + " " + num(sum(d, second).wait_s, 2) + " s"};
}

SummaryVerdict f12_memory_prevents_loops(const FindingsData& d) {
  const double r4 = sum(d, 4).repeat_encounters, r5 = sum(d, 5).repeat_encounters,
               r6 = sum(d, 6).repeat_encounters;
  return {{r4, r5, r6},
          r4 > 0 && r5 <= 0.1 * r4 && r6 <= 0.1 * r4,
          "repeat encounters per vehicle: config 4 " + num(r4, 3) + ", config 5 " + num(r5, 3) +
              ", config 6 " + num(r6, 3)};
}

// F11 compares rows with each other: for each (obstacles, pattern), Config 4's travel at the
// largest vehicle count against the smallest.
void f11_config4_grows_with_vehicles(const FindingsData& d, Finding* f) {
  int tested = 0;
  std::vector<std::string> failures;
  for (const FindingsRow& lo : d.rows) {
    const FindingsRow* smallest = &lo;
    const FindingsRow* largest = &lo;
    bool first = true;
    for (const FindingsRow& r : d.rows) {
      if (r.obstacles != lo.obstacles || r.pattern != lo.pattern) continue;
      if (&r < &lo) first = false;  // this (obstacles, pattern) group was seen already
      if (r.vehicles < smallest->vehicles) smallest = &r;
      if (r.vehicles > largest->vehicles) largest = &r;
    }
    if (!first || smallest == largest) continue;
    const double a = cfg(*smallest, 4).travel_s, b = cfg(*largest, 4).travel_s;
    if (any_nan({a, b})) continue;
    ++tested;
    if (!(b > a)) {
      failures.push_back(std::to_string(lo.obstacles) + " obstacles, " +
                         (lo.pattern == Pattern::kLeftRight ? "LR" : "Rand") + ": " +
                         std::to_string(largest->vehicles) + " cars " + num(b) + " s vs " +
                         std::to_string(smallest->vehicles) + " cars " + num(a) + " s");
    }
  }
  if (tested == 0) {
    f->evidence = "needs at least two vehicle counts";
    return;
  }
  f->verdict = failures.empty() ? Verdict::kHolds : Verdict::kDoesNotHold;
  f->evidence = failures.empty() ? "holds in all " + std::to_string(tested) + " groups"
                                 : "fails in " + std::to_string(failures.size()) + " of " +
                                       std::to_string(tested) + " groups: ";
  for (size_t k = 0; k < failures.size(); ++k) f->evidence += (k ? "; " : "") + failures[k];
}

// One finding: its words and exactly one of the three kinds of test.
struct FindingCheck {
  const char* id;
  const char* claim;
  const char* source;
  RowTest row_test = nullptr;
  SummaryVerdict (*summary_test)(const FindingsData&) = nullptr;
  void (*rows_test)(const FindingsData&, Finding*) = nullptr;
};

const FindingCheck kFindings[] = {
    {"F1", "Config 4 (reroute without memory) has the highest travel time in every row",
     "Results: Overview; Table I", f1_config4_slowest},
    {"F2", "Config 6 cuts travel time by at least 40% against Config 4 in every row",
     "Detailed results: 'Improvement of Config 6 vs Config 4' (-42.4% to -75.7%)",
     f2_config6_beats_4_by_40},
    {"F3", "Configs 5 and 6 (memory) recalculate 1-3 times per vehicle in every row",
     "Computational stability (values rounded to integers, as Table I prints them)",
     f3_memory_recalculates_1_to_3},
    {"F4", "Config 4 needs 4-18 recalculations per vehicle in every row",
     "Computational stability (values rounded to integers, as Table I prints them)",
     f4_config4_recalculates_4_to_18},
    {"F5", "Config 3 (communication only) is within 10% of Config 2 in travel time",
     "Key findings: 'Information alone is insufficient' (36.79 s vs 36.16 s)", nullptr,
     f5_comm_alone_within_10},
    {"F6", "Rerouting without memory makes travel slower than not rerouting: Config 4 > Config 2",
     "Key findings: 'Catastrophic failure of memory-less rerouting' (+190.3%)", nullptr,
     f6_config4_slower_than_2},
    {"F7", "Config 6 cuts travel time by at least 40% against Config 4 over all conditions",
     "Table II: 'Config 6 vs. Config 4' (-69.0%)", nullptr, f7_config6_beats_4_overall},
    {"F8", "Config 6 travels and waits less than Config 2",
     "Table II: 'Config 6 vs. Config 2' (-10.0% travel, -52.9% wait)", nullptr, f8_config6_below_2},
    {"F9", "Config 5 travels and waits less than Config 2",
     "Key findings: 'OMM alone is highly effective' (-11% travel, -43% wait)", nullptr,
     f9_config5_below_2},
    {"F10", "Config 6 waits least of the configurations with obstacles (2-6)",
     "Table II (7.81 s against 9.43 s for Config 5)", nullptr, f10_config6_waits_least},
    {"F11",
     "Config 4's travel time grows with the vehicle count (largest count > smallest, for every "
     "obstacle count and pattern)",
     "Detailed results: 'Scaling with vehicle density'", nullptr, nullptr,
     f11_config4_grows_with_vehicles},
    {"F12",
     "Memory prevents routing loops: Configs 5 and 6 repeat-encounter obstacles at most 10% as "
     "often as Config 4",
     "The routing loop phenomenon (the paper gives no count)", nullptr, f12_memory_prevents_loops},
};

Finding run_check(const FindingCheck& check, const FindingsData& d) {
  if (check.row_test) return per_row(d, check.id, check.claim, check.source, check.row_test);
  Finding f{check.id, check.claim, check.source, Verdict::kNotTestable, ""};
  if (check.rows_test) {
    check.rows_test(d, &f);
    return f;
  }
  SummaryVerdict v = check.summary_test(d);
  for (double x : v.needed) {
    if (std::isnan(x)) {
      f.evidence = "the summary lacks the values this needs";
      return f;
    }
  }
  f.verdict = v.holds ? Verdict::kHolds : Verdict::kDoesNotHold;
  f.evidence = std::move(v.evidence);
  return f;
}

}  // namespace

std::vector<Finding> check_paper_findings(const FindingsData& d) {
  std::vector<Finding> out;
  for (const FindingCheck& check : kFindings) out.push_back(run_check(check, d));
  return out;
}

}  // namespace loopscope
