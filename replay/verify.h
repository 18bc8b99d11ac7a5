#pragma once
// Is a trace what the simulator says? Two checks:
//  1. metrics: every summary number recomputed from the events (replay/metrics_recorder.h);
//  2. re-run: the simulation run again from the header alone (network, vehicles, obstacle
//     windows, configuration) and its event stream compared line by line with the trace's
//     (receive lines left out when the header says so; for a clip, only what the clip
//     keeps), then its summary with the trace's.
// A trace that is reproducible passes both; otherwise the report says where it diverges.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/base/status.h"

namespace loopscope {

struct VerifyOptions {
  bool rerun = true;           // false: the metric check only
  size_t max_mismatches = 20;  // listed per check (all are counted)
  int threads = 1;             // the re-run's route threads (its events are the same on any)
};

struct VerifyReport {
  std::vector<std::string> warnings;  // the reader's (a trace cut short...)
  int64_t events = 0;
  bool complete = false;  // the summary line is there (else nothing can be checked)

  bool metrics_checked = false;
  int metric_mismatch_count = 0;
  std::vector<std::string> metric_mismatches;  // "summary.vehicles[3].wait_s: ..."

  bool rerun_requested = false;
  bool rerun_done = false;
  std::string rerun_note;       // why the re-run could not be done
  int64_t divergence_line = 0;  // first trace line that differs from the re-run (0: none)
  std::string trace_text;       // that line ("" when the trace's events ended first)
  std::string rerun_text;       // the re-run's line there ("" when the re-run ended first)
  int rerun_summary_mismatch_count = 0;
  std::vector<std::string> rerun_summary_mismatches;

  bool metrics_ok() const { return metrics_checked && metric_mismatch_count == 0; }
  bool rerun_ok() const {
    return rerun_done && divergence_line == 0 && rerun_summary_mismatch_count == 0;
  }
  bool ok() const { return complete && metrics_ok() && (!rerun_requested || rerun_ok()); }
};

// Fills *report. Returns an error (file, line, field) only when the trace cannot be read;
// mismatches are in the report.
Status verify_trace(const std::string& path, const VerifyOptions& options, VerifyReport* report);

}  // namespace loopscope
