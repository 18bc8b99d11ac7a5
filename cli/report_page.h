#pragma once
// The reproduction as one page (`loopscope report DIR`, docs/report.md): index.html of a paper
// output folder, from what report_command.cpp gathers there. Plain HTML and CSS: no script,
// no framework, no network, every link relative to the folder, so the folder can be zipped or
// served as it is and read in any browser, JavaScript or not.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "replay/trace_diff.h"
#include "sim/sweep/findings.h"
#include "sim/sweep/manifest.h"
#include "sim/sweep/paper_data.h"
#include "sim/sweep/tables.h"

namespace loopscope {

struct ReportFile {
  std::string path;  // relative to the folder
  int64_t bytes = 0;
  std::string sha256;
};

struct ReportFigure {
  std::string file;                        // what the page shows (SVG, else PNG)
  std::string title;                       // "Figure 4: the routing loop"
  std::string caption;                     // what it shows
  std::vector<std::string> other_formats;  // the same figure as PDF, PNG, ...
};

struct ReportVideo {
  std::string file, poster, subtitles, manifest;  // poster, subtitles may be empty
  std::string title, caption;
  int width = 0, height = 0;
  double fps = 0.0;
  int frames = 0;
  std::string command;  // the command line that made it
};

// One configuration of the default scenario (comparison.json).
struct ReportRun {
  int config = 0;
  std::string name;
  double travel_s = 0, wait_s = 0, recalculations = 0, encounters = 0, repeat_encounters = 0;
  double success_rate = 0;
  int messages = 0;
};

struct ReportInputs {
  std::string folder;  // as given, for the page's title
  SweepManifest manifest;
  SweepTables tables;
  PaperData paper;
  std::vector<Finding> ours, papers;     // the same checks on our numbers and on the paper's
  std::string default_scenario;          // "55 vehicles, 20 obstacles, left-right, seed 1"
  std::vector<ReportRun> runs;           // empty: no comparison.json
  std::optional<TraceDiff> memory_diff;  // Config 4 against Config 6 of the default scenario
  std::vector<ReportFigure> figures;
  std::vector<ReportVideo> videos;
  std::vector<std::string> studies;   // files under studies/ (images shown, others linked)
  std::vector<std::string> commands;  // how the folder was made
  std::vector<ReportFile> files;      // every file the page shows or links
};

std::string report_html(const ReportInputs& inputs);

// `text` with &, <, >, " escaped for HTML; a path as an href (percent-encoding what a URL may
// not hold).
std::string html_text(const std::string& text);
std::string html_href(const std::string& path);

}  // namespace loopscope
