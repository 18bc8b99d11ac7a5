#include "sim/sweep/comparison.h"

#include <cmath>

#include "sim/base/csv.h"
#include "sim/config.h"

namespace loopscope {

FindingsData findings_data(const SweepTables& t) {
  FindingsData d;
  auto values = [](const std::vector<MeanCi>& m) {
    FindingsValues v;
    v.travel_s = m[kTravel].mean;
    v.wait_s = m[kWait].mean;
    v.recalculations = m[kRecalculations].mean;
    v.repeat_encounters = m[kRepeatEncounters].mean;
    return v;
  };
  for (int veh : t.grid.vehicles) {
    for (int obs : t.grid.obstacles) {
      for (Pattern p : t.grid.patterns) {
        FindingsRow row{veh, obs, p, {}};
        for (int id : t.grid.configs) {
          row.configs[static_cast<size_t>(id - 1)] = values(t.find(veh, obs, p, id)->metrics);
        }
        d.rows.push_back(row);
      }
    }
  }
  for (const ConfigSummary& s : t.summary)
    d.summary[static_cast<size_t>(s.config - 1)] = values(s.metrics);
  return d;
}

FindingsData findings_data(const PaperData& paper) {
  FindingsData d;
  auto values = [](const PaperValues& p) {
    FindingsValues v;
    v.travel_s = p.travel_s;
    v.wait_s = p.wait_s;
    v.recalculations = p.recalculations;
    return v;  // the paper reports no repeat encounters
  };
  for (const PaperRow& r : paper.table1) {
    FindingsRow row{r.vehicles, r.obstacles, r.pattern, {}};
    for (size_t k = 0; k < 6; ++k) row.configs[k] = values(r.configs[k]);
    d.rows.push_back(row);
  }
  for (size_t k = 0; k < 6; ++k) d.summary[k] = values(paper.table2[k]);
  return d;
}

namespace {

std::string ci_text(const MeanCi& ci, int decimals) {
  if (std::isnan(ci.lo)) return "n/a";
  return "[" + fixed_number(ci.lo, decimals) + ", " + fixed_number(ci.hi, decimals) + "]";
}

std::string pct(double p) {
  if (std::isnan(p)) return "-";
  const std::string t = fixed_number(p, 1);
  return (p > 0 ? "+" : "") + t + "%";
}

std::string join_ints(const std::vector<int>& v) {
  std::string s;
  for (int x : v) s += (s.empty() ? "" : ", ") + std::to_string(x);
  return s;
}

double paper_value(const PaperValues& v, int metric) {
  return metric == kTravel ? v.travel_s : metric == kWait ? v.wait_s : v.recalculations;
}

// "ours [CI] | paper" for one metric.
std::string cells(const MeanCi& ours, const PaperValues* paper, int metric, int decimals) {
  return fixed_number(ours.mean, decimals) + " " + ci_text(ours, decimals) + " | " +
         (paper ? fixed_number(paper_value(*paper, metric), decimals) : std::string("-"));
}

// Our share of trips unfinished at the horizon.
std::string unfinished(const std::vector<MeanCi>& m, int decimals) {
  return fixed_number(100.0 * (1.0 - m[kSuccessRate].mean), decimals) + "%";
}

std::string intro_md(const SweepTables& t, const SweepDescription& desc) {
  std::string patterns;
  for (Pattern p : t.grid.patterns)
    patterns += std::string(patterns.empty() ? "" : ", ") + pattern_name(p);
  return "# Our sweep beside the paper\n\n"
         "Grid: vehicles {" +
         join_ints(t.grid.vehicles) + "} x obstacles {" + join_ints(t.grid.obstacles) +
         "} x patterns {" + patterns + "} x configurations {" + join_ints(t.grid.configs) + "}, " +
         std::to_string(t.grid.trials) + " trials per cell, master seed " +
         std::to_string(desc.seed) + ", network " + desc.network +
         ".\n\n"
         "Ours: the mean per vehicle over trials, then its 95% confidence interval over trials "
         "(Student t; n/a with one trial). Paper: the Tables I and II of Saifullah and "
         "Palmer, Multi-Agent Coordination in Autonomous Vehicle Routing (The College of "
         "Wooster), typed into assets/paper/. The model is not tuned toward the paper's numbers; "
         "docs/sweep.md "
         "discusses where and why they differ.\n\n";
}

std::string table2_md(const SweepTables& t, const PaperData& paper, const std::vector<int>& order) {
  std::string out =
      "## Table II: over all conditions\n\n"
      "Unfinished: our trips still travelling at the horizon; their travel time counts the "
      "horizon, so a mean with many of them is a floor (the paper reports no such share).\n\n"
      "| Configuration | Travel (s) ours [95% CI] | paper | Unfinished ours | "
      "Wait (s) ours [95% CI] | paper | Recalc. ours [95% CI] | paper |\n"
      "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (int id : order) {
    const ConfigSummary* s = t.find_summary(id);
    const PaperValues* p = &paper.table2[static_cast<size_t>(id - 1)];
    out += "| " + std::to_string(id) + ". " + config_by_id(id).name + " | " +
           cells(s->metrics[kTravel], p, kTravel, 2) + " | " + unfinished(s->metrics, 1) + " | " +
           cells(s->metrics[kWait], p, kWait, 2) + " | " +
           cells(s->metrics[kRecalculations], p, kRecalculations, 2) + " |\n";
  }
  if (t.comparisons.empty()) return out;
  out +=
      "\n| Comparison | Travel ours | paper | Wait ours | paper | Recalc. ours | paper |\n"
      "|---|---:|---:|---:|---:|---:|---:|\n";
  for (const ConfigComparison& c : t.comparisons) {
    const PaperValues& a = paper.table2[static_cast<size_t>(c.config - 1)];
    const PaperValues& b = paper.table2[static_cast<size_t>(c.baseline - 1)];
    out += "| Config " + std::to_string(c.config) + " vs Config " + std::to_string(c.baseline);
    for (int m : {kTravel, kWait, kRecalculations}) {
      out += " | " + pct(c.percent[static_cast<size_t>(m)]) + " | " +
             pct(percent_change(paper_value(a, m), paper_value(b, m)));
    }
    out += " |\n";
  }
  return out;
}

// The paper's Table II is not the plain mean of its own Table I rows; say so, so that a
// reader comparing our summary with either knows which one we match by construction.
std::string paper_table2_note_md(const PaperData& paper) {
  if (paper.table1.empty()) return "";
  std::string out =
      "\nOur Table II is by construction the mean of our Table I rows. The paper's is not "
      "the plain mean of its own Table I rows (travel time, s):\n\n"
      "| Configuration | Table II | mean of Table I |\n|---|---:|---:|\n";
  for (int id : {1, 2, 3, 5, 4, 6}) {
    double total = 0.0;
    for (const PaperRow& r : paper.table1) total += r.configs[static_cast<size_t>(id - 1)].travel_s;
    out += "| " + std::to_string(id) + " | " +
           fixed_number(paper.table2[static_cast<size_t>(id - 1)].travel_s, 2) + " | " +
           fixed_number(total / static_cast<double>(paper.table1.size()), 2) + " |\n";
  }
  return out;
}

std::string table1_md(const SweepTables& t, const PaperData& paper, const std::vector<int>& order) {
  std::string out =
      "\n## Table I: every condition\n\n"
      "| Cars | Obs | Pattern | Configuration | Travel (s) ours [95% CI] | paper | "
      "Unfinished ours | Wait (s) ours [95% CI] | paper | Recalc. ours [95% CI] | paper |\n"
      "|---:|---:|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (int v : t.grid.vehicles) {
    for (int o : t.grid.obstacles) {
      for (Pattern p : t.grid.patterns) {
        const PaperRow* row = paper.find(v, o, p);
        for (int id : order) {
          const auto& m = t.find(v, o, p, id)->metrics;
          const PaperValues* pv = row ? &row->configs[static_cast<size_t>(id - 1)] : nullptr;
          out += "| " + std::to_string(v) + " | " + std::to_string(o) + " | " + pattern_name(p) +
                 " | " + std::to_string(id) + " " + paper_config_label(id) + " | " +
                 cells(m[kTravel], pv, kTravel, 1) + " | " + unfinished(m, 0) + " | " +
                 cells(m[kWait], pv, kWait, 1) + " | " +
                 cells(m[kRecalculations], pv, kRecalculations, 1) + " |\n";
        }
      }
    }
  }
  return out;
}

std::string findings_md(const SweepTables& t, const PaperData& paper) {
  const std::vector<Finding> theirs = check_paper_findings(findings_data(paper));
  const std::vector<Finding> ours = check_paper_findings(findings_data(t));
  int held = 0, testable = 0;
  for (const Finding& f : ours) {
    if (f.verdict != Verdict::kNotTestable) ++testable;
    if (f.verdict == Verdict::kHolds) ++held;
  }
  std::string out = "\n## The paper's findings\n\nOn our data " + std::to_string(held) + " of " +
                    std::to_string(testable) +
                    " testable findings hold. Each is also checked on the paper's own numbers (its "
                    "Table I for per-row findings, its Table II for the others).\n\n"
                    "| # | Finding (where the paper says it) | On the paper's numbers | On ours |\n"
                    "|---|---|---|---|\n";
  for (size_t k = 0; k < ours.size(); ++k) {
    out += "| " + ours[k].id + " | " + ours[k].claim + " (" + ours[k].source + ") | **" +
           verdict_name(theirs[k].verdict) + "**: " + theirs[k].evidence + " | **" +
           verdict_name(ours[k].verdict) + "**: " + ours[k].evidence + " |\n";
  }
  return out;
}

}  // namespace

std::string paper_comparison_md(const SweepTables& t, const PaperData& paper,
                                const SweepDescription& desc) {
  const std::vector<int> order = paper_column_order(t.grid.configs);
  return intro_md(t, desc) + table2_md(t, paper, order) + paper_table2_note_md(paper) +
         table1_md(t, paper, order) + findings_md(t, paper);
}

}  // namespace loopscope
