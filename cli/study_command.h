#pragma once
// `loopscope study FILE.json --out DIR`: one scenario parameter swept over its values
// (docs/studies.md). Writes DIR/study.csv and DIR/summary.md, then the charts of the study's
// metrics as PNG and PDF through the drawing module (`plot lines --study DIR`), so the binary
// itself still draws nothing.

#include <string>

#include <CLI/CLI.hpp>

namespace loopscope {

struct StudyCommandOptions {
  std::string study;  // the study file
  std::string out;    // default: outputs/studies/<the file's stem>
  int threads = 0;
  bool no_charts = false;
  bool quiet = false;
  bool overwrite = false;  // replace an earlier run's study files in `out`
};

CLI::App* add_study_command(CLI::App& app, StudyCommandOptions* options);
// 0 on success; 2 for a bad study file (a key, value or field), 1 for anything else (a file
// that cannot be read or written, the drawing module missing).
int study_command(const StudyCommandOptions& options);

}  // namespace loopscope
