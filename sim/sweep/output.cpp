#include "sim/sweep/output.h"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "sim/base/file_io.h"
#include "sim/base/input_limits.h"
#include "sim/base/output_folder.h"
#include "sim/sweep/checkpoint.h"
#include "sim/sweep/comparison.h"

namespace loopscope {

namespace {
constexpr std::string_view kSweepFiles[] = {
    "runs.csv",   "vehicles.csv", "manifest.json", "summary.csv",         "summary.md",
    "table1.csv", "table1.md",    "table1.tex",    "paper-comparison.md", kCheckpointDirName};
}  // namespace

bool is_sweep_file(std::string_view name) {
  for (std::string_view f : kSweepFiles) {
    if (name == f) return true;
  }
  return false;
}

Status prepare_sweep_folder(const std::string& dir, const SweepManifest& manifest, bool resume,
                            bool overwrite, bool* complete) {
  *complete = false;
  const std::string folder = dir.empty() ? "." : dir;
  std::vector<std::string> found = entries_matching(folder, is_sweep_file);
  if (found.empty()) return Status::Ok();
  if (overwrite) return remove_entries(folder, found);
  const bool has_checkpoint =
      std::find(found.begin(), found.end(), kCheckpointDirName) != found.end();
  // A checkpoint is check_checkpoint_use's business, resumed or refused there.
  if (has_checkpoint) return Status::Ok();
  if (resume) {
    std::string text;
    SweepManifest theirs;
    const std::string name = (std::filesystem::path(folder) / "manifest.json").string();
    if (read_file(name, limits::kMaxSweepFileBytes, "a sweep manifest", &text).ok() &&
        parse_sweep_manifest(text, name, &theirs).ok() &&
        sweep_difference(manifest, theirs).empty() && theirs.shard.index == manifest.shard.index) {
      *complete = true;
      return Status::Ok();
    }
  }
  return Status::InvalidArgument(
      folder + " already holds " + (resume ? "another sweep's files" : "an earlier sweep's files") +
      " (" + entry_list(found, 4) + "), which would mix with this sweep's");
}

Status add_sweep_reports(OutputFileSet* files, const SweepManifest& manifest,
                         std::span<const RunRecord> records, const PaperData& paper,
                         SweepTables* tables_out) {
  SweepTables tables;
  if (Status s = build_sweep_tables(manifest.grid, records, &tables); !s.ok()) return s;
  SweepDescription desc;
  desc.seed = manifest.seed;
  desc.network = manifest.network_name + " (" + std::to_string(manifest.network_nodes) +
                 " nodes, " + std::to_string(manifest.network_arcs) + " arcs)";
  Status s;
  if (s = files->add("summary.csv", summary_csv(tables)); !s.ok()) return s;
  if (s = files->add("summary.md", summary_md(tables)); !s.ok()) return s;
  if (s = files->add("table1.csv", table1_csv(tables)); !s.ok()) return s;
  if (s = files->add("table1.md", table1_md(tables)); !s.ok()) return s;
  if (s = files->add("table1.tex", table1_tex(tables)); !s.ok()) return s;
  // The paper measured its own model: a grid that varies scenario keys has no paper to match.
  const std::string comparison =
      manifest.grid.vary.empty() && manifest.grid.scenario == ScenarioSettings{}
          ? paper_comparison_md(tables, paper, desc)
          : "# Comparison with the paper\n\nThis grid plays scenario keys the paper did not "
            "vary (its \"scenario\" or \"vary\", docs/sweep.md), so there is no published "
            "number to compare with: see table1.md.\n";
  if (s = files->add("paper-comparison.md", comparison); !s.ok()) return s;
  if (tables_out) *tables_out = std::move(tables);
  return Status::Ok();
}

namespace {

// A fresh checkpoint, or the one an interrupted run of this sweep left (with --resume).
Status open_checkpoint(const std::string& dir, const SweepManifest& manifest, bool resume,
                       std::unique_ptr<SweepCheckpoint>* checkpoint, SweepWriteReport* report) {
  std::error_code ec;
  if (resume && std::filesystem::exists(checkpoint_dir(dir), ec)) {
    if (Status s = SweepCheckpoint::reopen(dir, manifest, checkpoint); !s.ok()) return s;
    report->resumed = true;
    report->runs_resumed = (*checkpoint)->runs_done();
    report->dropped_records = (*checkpoint)->dropped_records();
    return Status::Ok();
  }
  if (Status s = create_directories(dir.empty() ? "." : dir); !s.ok()) return s;
  return SweepCheckpoint::create(dir, manifest, checkpoint);
}

// Formatting the rows is most of the writing work: it happens on the worker threads, and
// the per-vehicle values are dropped before a cell waits for its turn.
void prepare_rows(RunCommandLines& commands, uint64_t master_seed, const NodeNames& names,
                  CellResult& cell) {
  std::string runs_text, vehicles_text;
  const std::vector<RunRecord> cell_runs = cell_records(commands.grid(), cell, master_seed);
  for (size_t k = 0; k < cell_runs.size(); ++k) {
    append_runs_csv_row(commands, cell_runs[k], &runs_text);
    append_vehicles_csv_rows(cell_runs[k], cell.runs[k].vehicles, &vehicles_text, &names);
    std::vector<VehicleMetrics>().swap(cell.runs[k].vehicles);
  }
  cell.prepared = {std::move(runs_text), std::move(vehicles_text)};
}

// The final files from a checkpoint that holds every cell, in grid order; the manifest last,
// so a directory whose manifest is in place is complete.
Status write_final_files(const std::string& dir, const SweepManifest& manifest,
                         const SweepCheckpoint& checkpoint, const PaperData& paper,
                         const std::atomic<bool>* stop, SweepTables* tables,
                         SweepWriteReport* report) {
  OutputFileSet files(dir);
  const std::string runs_text = checkpoint.runs_csv();
  std::vector<RunRecord> records;
  if (Status s =
          parse_runs_csv(runs_text, checkpoint_dir(dir) + "/runs.csv", manifest.grid, &records);
      !s.ok()) {
    return s;
  }
  if (Status s = files.add("runs.csv", runs_text); !s.ok()) return s;
  OutputStream* vehicles = nullptr;
  if (Status s = files.open_stream("vehicles.csv", &vehicles); !s.ok()) return s;
  bool interrupted = false;
  if (Status s = checkpoint.write_vehicles_csv(vehicles, stop, &interrupted); !s.ok()) return s;
  if (interrupted) {
    report->interrupted = true;
    return Status::Ok();  // `files` removes its temporaries; the checkpoint is whole
  }
  if (manifest.shard.whole()) {
    if (Status s = add_sweep_reports(&files, manifest, records, paper, tables); !s.ok()) return s;
  }
  if (Status s = files.add("manifest.json", sweep_manifest_json(manifest)); !s.ok()) return s;
  return files.commit();
}

}  // namespace

Status write_sweep(const Network& network, const SweepGrid& grid, const SweepRunOptions& options,
                   const PaperData& paper, const std::string& dir, SweepTables* tables,
                   const SweepWriteOptions& write_options, SweepWriteReport* report_out) {
  SweepWriteReport scratch;
  SweepWriteReport& report = report_out ? *report_out : scratch;
  report = SweepWriteReport{};
  const SweepManifest manifest = make_sweep_manifest(network, grid, options.seed, options.shard);
  report.runs =
      options.shard.cells_in(grid.cell_count()) * static_cast<int64_t>(grid.configs.size());
  if (Status s = check_checkpoint_use(dir, manifest, write_options.resume); !s.ok()) return s;
  std::unique_ptr<SweepCheckpoint> checkpoint;
  if (Status s = open_checkpoint(dir, manifest, write_options.resume, &checkpoint, &report);
      !s.ok()) {
    return s;
  }
  if (options.runs_done) options.runs_done->fetch_add(checkpoint->runs_done());

  SweepRunOptions run_options = options;
  const NodeNames names(network);
  RunCommandLines commands(grid);
  run_options.prepare = [&commands, &names, seed = options.seed](CellResult& cell) {
    prepare_rows(commands, seed, names, cell);
  };
  run_options.skip_cell = [&checkpoint](int64_t cell) { return checkpoint->has_cell(cell); };
  // The checkpoint records each row's cell, so cells go there as they finish: a stop loses
  // none. The final files are written in grid order from it.
  run_options.any_order = true;
  Status s = run_sweep(network, grid, run_options, [&](CellResult&& cell) {
    if (Status a = checkpoint->append(cell.cell.index, cell.prepared[0], cell.prepared[1]);
        !a.ok()) {
      return a;
    }
    if (write_options.on_checkpoint) write_options.on_checkpoint(checkpoint->cells_done());
    return Status::Ok();
  });
  report.runs_finished = checkpoint->runs_done();
  const bool complete = report.runs_finished == report.runs;
  const bool stopped = options.stop && options.stop->load();
  if (!s.ok() || (stopped && !complete)) {
    const Status synced = checkpoint->sync();
    if (s.ok()) s = synced;
    if (!s.ok() && report.runs_finished == 0 && !report.resumed) {
      (void)checkpoint->remove();  // nothing worth keeping
    }
    report.interrupted = s.ok();
    return s;
  }
  s = write_final_files(dir, manifest, *checkpoint, paper, options.stop, tables, &report);
  if (!s.ok() || report.interrupted) return s;
  // The final files are in place: the checkpoint has served (a failure to remove it only
  // leaves a complete checkpoint, which --resume would turn into the same files).
  return checkpoint->remove();
}
}  // namespace loopscope
