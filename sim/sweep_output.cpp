#include "sim/sweep_output.h"

#include "sim/sweep_comparison.h"

namespace loopscope {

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
  if (s = files->add("paper-comparison.md", paper_comparison_md(tables, paper, desc)); !s.ok()) {
    return s;
  }
  if (tables_out) *tables_out = std::move(tables);
  return Status::Ok();
}

Status write_sweep(const Network& network, const SweepGrid& grid, const SweepRunOptions& options,
                   const PaperData& paper, const std::string& dir, SweepTables* tables) {
  OutputFileSet files(dir);
  OutputStream* runs = nullptr;
  OutputStream* vehicles = nullptr;
  if (Status s = files.open_stream("runs.csv", &runs); !s.ok()) return s;
  if (Status s = files.open_stream("vehicles.csv", &vehicles); !s.ok()) return s;
  runs->write(runs_csv_header());
  vehicles->write(vehicles_csv_header());

  std::vector<RunRecord> records;
  records.reserve(static_cast<size_t>(options.shard.cells_in(grid.cell_count())) *
                  grid.configs.size());
  SweepRunOptions run_options = options;
  // Formatting the rows is most of the writing work: it happens on the worker threads, and
  // the per-vehicle values are dropped before a cell waits for its turn.
  run_options.prepare = [&grid](CellResult& cell) {
    std::string runs_text, vehicles_text;
    const std::vector<RunRecord> cell_runs = cell_records(grid, cell);
    for (size_t k = 0; k < cell_runs.size(); ++k) {
      append_runs_csv_row(cell_runs[k], &runs_text);
      append_vehicles_csv_rows(cell_runs[k], cell.runs[k].vehicles, &vehicles_text);
      std::vector<VehicleMetrics>().swap(cell.runs[k].vehicles);
    }
    cell.prepared = {std::move(runs_text), std::move(vehicles_text)};
  };
  Status s = run_sweep(network, grid, run_options, [&](CellResult&& cell) {
    for (RunRecord& r : cell_records(grid, cell)) records.push_back(std::move(r));
    runs->write(cell.prepared[0]);
    vehicles->write(cell.prepared[1]);
    return Status::Ok();
  });
  if (!s.ok()) return s;

  const SweepManifest manifest = make_sweep_manifest(network, grid, options.seed, options.shard);
  if (options.shard.whole()) {
    if (s = add_sweep_reports(&files, manifest, records, paper, tables); !s.ok()) return s;
  }
  // The manifest goes last: a directory whose manifest is in place is complete.
  if (s = files.add("manifest.json", sweep_manifest_json(manifest)); !s.ok()) return s;
  return files.commit();
}

}  // namespace loopscope
