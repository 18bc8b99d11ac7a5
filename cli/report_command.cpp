#include "cli/report_command.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <system_error>

#include <nlohmann/json.hpp>

#include "cli/assets.h"
#include "cli/exit_code.h"
#include "cli/report_page.h"
#include "sim/base/file_io.h"
#include "sim/base/input_limits.h"
#include "sim/base/sha256.h"
#include "sim/sweep/comparison.h"
#include "sim/sweep/records.h"

namespace loopscope {

namespace fs = std::filesystem;

CLI::App* add_report_command(CLI::App& app, ReportCommandOptions* o) {
  CLI::App* cmd = app.add_subcommand(
      "report",
      "Write DIR/index.html: a paper output folder as one page (tables, findings, "
      "figures, videos, provenance)");
  cmd->add_option("dir", o->dir, "The folder make paper (or sweep --out) wrote")->required();
  cmd->add_flag("--quiet", o->quiet, "Print nothing on success");
  return cmd;
}

namespace {

using json = nlohmann::json;

bool exists(const std::string& dir, const std::string& file) {
  std::error_code ec;
  return fs::is_regular_file(fs::path(dir) / file, ec);
}

Status read_text(const std::string& dir, const std::string& file, std::string* out) {
  return read_file((fs::path(dir) / file).string(), limits::kMaxSweepFileBytes, "a report input",
                   out);
}

// The sweep: its manifest, runs, tables and findings. Refused, naming every missing file,
// when the folder has none.
Status read_sweep(const std::string& dir, ReportInputs* in) {
  std::string missing;
  for (const char* f : {"manifest.json", "runs.csv"}) {
    if (!exists(dir, f)) missing += std::string(missing.empty() ? "" : ", ") + f;
  }
  if (!missing.empty()) {
    return Status::NotFound(dir + ": not a sweep's folder: " + missing +
                            " missing (make paper or loopscope sweep --out " + dir +
                            " writes them); nothing written");
  }
  std::string text;
  if (Status s = read_text(dir, "manifest.json", &text); !s.ok()) return s;
  if (Status s = parse_sweep_manifest(text, dir + "/manifest.json", &in->manifest); !s.ok())
    return s;
  if (Status s = read_text(dir, "runs.csv", &text); !s.ok()) return s;
  std::vector<RunRecord> records;
  if (Status s = parse_runs_csv(text, dir + "/runs.csv", &records); !s.ok()) return s;
  if (Status s = build_sweep_tables(in->manifest.grid, records, &in->tables); !s.ok()) {
    return s.prefixed(dir + "/runs.csv: ");
  }
  if (Status s = load_paper_data(asset_dir() + "/paper", &in->paper); !s.ok()) return s;
  in->ours = check_paper_findings(findings_data(in->tables));
  in->papers = check_paper_findings(findings_data(in->paper));
  return Status::Ok();
}

// comparison.json: the six configurations of the default scenario (optional).
Status read_default_runs(const std::string& dir, ReportInputs* in) {
  if (!exists(dir, "comparison.json")) return Status::Ok();
  std::string text;
  if (Status s = read_text(dir, "comparison.json", &text); !s.ok()) return s;
  const json j = json::parse(text, nullptr, false);
  try {
    const json& sc = j.at("scenario");
    in->default_scenario = std::to_string(sc.at("vehicles").get<int>()) + " vehicles, " +
                           std::to_string(sc.at("obstacles").get<int>()) + " obstacles, " +
                           sc.at("pattern").get<std::string>() + ", seed " +
                           std::to_string(j.at("seed").get<uint64_t>()) + ", network " +
                           j.at("network").at("name").get<std::string>();
    for (const json& r : j.at("runs")) {
      const json& m = r.at("mean");
      in->runs.push_back({r.at("config").get<int>(), r.at("name").get<std::string>(),
                          m.at("travel_s").get<double>(), m.at("wait_s").get<double>(),
                          m.at("recalculations").get<double>(), m.at("encounters").get<double>(),
                          m.at("repeat_encounters").get<double>(),
                          r.at("success_rate").get<double>(), r.at("messages").get<int>()});
    }
  } catch (const json::exception& e) {
    return Status::Corrupt(dir + "/comparison.json: not what loopscope run --json writes (" +
                           e.what() + ")");
  }
  return Status::Ok();
}

Status read_memory_diff(const std::string& dir, ReportInputs* in) {
  const std::string a = "traces/default.c4.jsonl", b = "traces/default.c6.jsonl";
  if (!exists(dir, a) || !exists(dir, b)) return Status::Ok();
  TraceDiff d;
  if (Status s = diff_traces((fs::path(dir) / a).string(), (fs::path(dir) / b).string(), &d);
      !s.ok()) {
    return s;
  }
  d.a_path = a;
  d.b_path = b;
  in->memory_diff = std::move(d);
  return Status::Ok();
}

struct KnownFigure {
  const char* stem;
  const char* title;
  const char* caption;
};

constexpr KnownFigure kFigures[] = {
    {"figures/fig2_network", "Figure 2: the network",
     "The road network with every obstacle node of the default scenario and example "
     "trajectories (a Config 4 run)."},
    {"figures/fig4_routing_loop", "Figure 4: the routing loop",
     "Six moments of the clearest loop replay's loop finder reports, in the paper's order."},
    {"figures/fig5_boxplot_15v_6obs", "Figure 5: travel time, 15 vehicles, 6 obstacles",
     "Per-vehicle travel time by configuration (left-right), over the sweep's trials."},
    {"figures/fig6_boxplot_55v_20obs", "Figure 6: travel time, 55 vehicles, 20 obstacles",
     "Per-vehicle travel time by configuration (left-right), over the sweep's trials."},
    {"figures/fig7_lines_6obs", "Figure 7: mean travel time, 6 obstacles",
     "Mean travel time per configuration, one line per vehicle count, 95% CI bands."},
    {"figures/fig8_lines_20obs", "Figure 8: mean travel time, 20 obstacles",
     "Mean travel time per configuration, one line per vehicle count, 95% CI bands."},
};

void find_figures(const std::string& dir, ReportInputs* in) {
  for (const KnownFigure& f : kFigures) {
    ReportFigure fig;
    for (const char* ext : {".svg", ".png", ".pdf"}) {
      const std::string file = std::string(f.stem) + ext;
      if (!exists(dir, file)) continue;
      if (fig.file.empty() && std::string(ext) != ".pdf") {
        fig.file = file;
      } else {
        fig.other_formats.push_back(file);
      }
    }
    if (fig.file.empty()) continue;
    fig.title = f.title;
    fig.caption = f.caption;
    in->figures.push_back(std::move(fig));
  }
}

// The command a `render loop` manifest's options stand for (its non-default flags).
std::string loop_command(const json& o, const std::string& file) {
  std::string c = "loopscope render loop";
  if (o.contains("trace") && o["trace"].is_string() && !o["trace"].get<std::string>().empty()) {
    c += " " + o["trace"].get<std::string>();
  } else if (o.contains("scenario") && o["scenario"].is_object()) {
    c += " --seed " + std::to_string(o["scenario"].value("seed", uint64_t{1}));
  }
  if (o.value("side_by_side", false)) c += " --side-by-side";
  if (o.value("plain", false)) c += " --plain";
  if (o.value("colour_all", false)) c += " --colour-all";
  return c + " -o " + file;
}

Status read_video(const std::string& dir, const std::string& file, ReportInputs* in) {
  const std::string manifest = file + ".frames.json";
  if (!exists(dir, manifest)) return Status::Ok();  // shown only with what it holds
  std::string text;
  if (Status s = read_text(dir, manifest, &text); !s.ok()) return s;
  const json j = json::parse(text, nullptr, false);
  ReportVideo v;
  try {
    v.width = j.at("width").get<int>();
    v.height = j.at("height").get<int>();
    v.fps = j.at("fps").get<double>();
    v.frames = j.at("count").get<int>();
    v.command = j.at("command").get<std::string>() == "render loop"
                    ? loop_command(j.at("options"), file)
                    : "loopscope " + j.at("command").get<std::string>() + " ... -o " + file;
    v.caption = j.at("options").value("side_by_side", false)
                    ? "The same draw under Config 4 (left) and Config 6 (right), in step."
                    : "The clearest Config 4 loop, the camera following the looping vehicle.";
  } catch (const json::exception& e) {
    return Status::Corrupt(dir + "/" + manifest + ": not a frame manifest (" + e.what() + ")");
  }
  v.file = file;
  v.manifest = manifest;
  if (exists(dir, file + ".poster.png")) v.poster = file + ".poster.png";
  if (exists(dir, file + ".vtt")) v.subtitles = file + ".vtt";
  v.title = fs::path(file).stem().string();
  in->videos.push_back(std::move(v));
  return Status::Ok();
}

Status find_videos(const std::string& dir, ReportInputs* in) {
  std::vector<std::string> mp4;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.is_regular_file() && e.path().extension() == ".mp4") mp4.push_back(e.path().filename());
  }
  std::sort(mp4.begin(), mp4.end());
  for (const std::string& f : mp4) {
    if (Status s = read_video(dir, f, in); !s.ok()) return s;
  }
  return Status::Ok();
}

void find_studies(const std::string& dir, ReportInputs* in) {
  const fs::path root = fs::path(dir) / "studies";
  std::error_code ec;
  if (!fs::is_directory(root, ec)) return;
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    if (it->is_regular_file()) in->studies.push_back(fs::relative(it->path(), dir, ec).string());
  }
  std::sort(in->studies.begin(), in->studies.end());
}

void add_file(const std::string& dir, const std::string& file, std::vector<std::string>* out) {
  if (exists(dir, file) && std::find(out->begin(), out->end(), file) == out->end()) {
    out->push_back(file);
  }
}

// Every file the page shows or links, with its size and SHA-256.
Status checksum_files(const std::string& dir, ReportInputs* in) {
  std::vector<std::string> files;
  for (const char* f :
       {"manifest.json", "runs.csv", "vehicles.csv", "summary.csv", "summary.md", "table1.csv",
        "table1.md", "table1.tex", "paper-comparison.md", "comparison.json", "comparison.txt"}) {
    add_file(dir, f, &files);
  }
  for (const ReportFigure& f : in->figures) {
    add_file(dir, f.file, &files);
    for (const std::string& o : f.other_formats) add_file(dir, o, &files);
  }
  for (const ReportVideo& v : in->videos) {
    for (const std::string& f : {v.file, v.poster, v.subtitles, v.manifest}) {
      if (!f.empty()) add_file(dir, f, &files);
    }
  }
  std::error_code ec;
  std::vector<std::string> traces;
  for (const auto& e : fs::directory_iterator(fs::path(dir) / "traces", ec)) {
    if (e.is_regular_file()) traces.push_back("traces/" + e.path().filename().string());
  }
  std::sort(traces.begin(), traces.end());
  for (const std::string& t : traces) add_file(dir, t, &files);
  for (const std::string& s : in->studies) add_file(dir, s, &files);
  for (const std::string& f : files) {
    const std::string path = (fs::path(dir) / f).string();
    Sha256Digest d;
    if (Status s = sha256_file(path, &d); !s.ok()) return s;
    in->files.push_back({f, static_cast<int64_t>(fs::file_size(path, ec)), sha256_hex(d)});
  }
  return Status::Ok();
}

void describe_commands(const std::string& dir, ReportInputs* in) {
  const std::string seed = std::to_string(in->manifest.seed);
  if (!in->runs.empty()) {
    in->commands.push_back(
        "loopscope run --config all --seed " + seed +
        " --trace traces/default.jsonl   # comparison.txt, --json: comparison.json");
  }
  in->commands.push_back("loopscope sweep --seed " + seed + " --out " + dir + "   # " +
                         std::to_string(in->manifest.grid.run_count()) + " runs");
  if (!in->figures.empty()) {
    in->commands.push_back("loopscope plot boxplot|lines --runs " + dir + " ...   # Figures 5-8");
    in->commands.push_back(
        "loopscope render figure traces/config4.jsonl --figure 2|4 ...   # Figures 2, 4");
  }
  for (const ReportVideo& v : in->videos) in->commands.push_back(v.command);
  in->commands.push_back("loopscope report " + dir);
}

}  // namespace

int report_command(const ReportCommandOptions& o) {
  const auto fail = [](const Status& s) { return report_failure("report", s); };
  ReportInputs in;
  in.folder = o.dir;
  if (Status s = read_sweep(o.dir, &in); !s.ok()) return fail(s);
  if (Status s = read_default_runs(o.dir, &in); !s.ok()) return fail(s);
  if (Status s = read_memory_diff(o.dir, &in); !s.ok()) return fail(s);
  find_figures(o.dir, &in);
  if (Status s = find_videos(o.dir, &in); !s.ok()) return fail(s);
  find_studies(o.dir, &in);
  if (Status s = checksum_files(o.dir, &in); !s.ok()) return fail(s);
  describe_commands(o.dir, &in);
  const std::string path = (fs::path(o.dir) / "index.html").string();
  if (Status s = write_file(path, report_html(in)); !s.ok()) return fail(s);
  if (!o.quiet) {
    std::cout << "wrote " << path << ": " << in.figures.size() << " figures, " << in.videos.size()
              << " videos, " << in.files.size() << " files checksummed"
              << (in.studies.empty() ? "" : ", studies") << "\n";
  }
  return 0;
}

}  // namespace loopscope
