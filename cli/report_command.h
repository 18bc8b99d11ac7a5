#pragma once
// `loopscope report DIR`: DIR/index.html, the reproduction as one page, from a paper output
// folder (what `make paper` writes; docs/report.md): Tables I and II beside the paper's
// numbers, the findings, Figures 2 and 4-8, both loop videos with their posters and
// subtitles, the six configurations of the default scenario and what memory changes between
// Config 4 and Config 6 (replay/trace_diff.h), the studies when DIR has a studies/ folder,
// and provenance with every shown file's SHA-256.
//
// It is in the loopscope binary, not the drawing module: it draws nothing (the figures,
// posters and videos are files already made; a video's size and length come from its frame
// manifest), it reads the sweep with sim/sweep's own code, and so it runs where no drawing
// library is installed and starts in milliseconds.

#include <string>

#include <CLI/CLI.hpp>

namespace loopscope {

struct ReportCommandOptions {
  std::string dir;
  bool quiet = false;
};

CLI::App* add_report_command(CLI::App& app, ReportCommandOptions* options);
// 0; 1 when DIR holds no sweep (it names the missing files and writes nothing) or a file
// there does not read.
int report_command(const ReportCommandOptions& options);

}  // namespace loopscope
