#include "sim/sweep/merge.h"

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "sim/base/csv.h"
#include "sim/sweep/records.h"
#include "sim/sweep/manifest.h"
#include "sim/sweep/output.h"

namespace loopscope {

namespace {

std::string in_dir(const std::string& dir, const char* file) {
  return (std::filesystem::path(dir) / file).string();
}

Status read_text(const std::string& path, std::string* text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::Error(path + ": cannot open (is this a sweep output directory?)");
  std::ostringstream s;
  s << in.rdbuf();
  *text = s.str();
  return Status::Ok();
}

// Checks that a shard's runs.csv holds exactly its runs, in order, as the grid defines them.
Status check_shard_runs(const SweepManifest& m, const std::string& name,
                        const std::vector<RunRecord>& runs) {
  const auto nconf = static_cast<int64_t>(m.grid.configs.size());
  const int64_t expected = m.shard.cells_in(m.grid.cell_count()) * nconf;
  if (static_cast<int64_t>(runs.size()) != expected) {
    return Status::Error(name + ": " + std::to_string(runs.size()) + " runs, but shard " +
                         m.shard.str() + " of this grid has " + std::to_string(expected));
  }
  for (size_t i = 0; i < runs.size(); ++i) {
    const RunRecord& r = runs[i];
    const int64_t slot = static_cast<int64_t>(i) / nconf;
    const int64_t k = static_cast<int64_t>(i) % nconf;
    const SweepCell cell = sweep_cell(m.grid, m.shard.index - 1 + slot * m.shard.count);
    const int64_t run = cell.index * nconf + k;
    const uint64_t seed = cell_seed(m.seed, cell.spec, cell.trial);
    const int config = m.grid.configs[static_cast<size_t>(k)];
    // The first field that differs from what the grid puts at this row, if any.
    std::string field, found, wanted;
    auto check = [&](const char* column, const auto& got, const auto& want) {
      if (field.empty() && !(got == want)) {
        field = column;
        found = std::to_string(got);
        wanted = std::to_string(want);
      }
    };
    check("run", r.run, run);
    check("cell", r.cell, cell.index);
    check("vehicles", r.vehicles, cell.spec.vehicles);
    check("obstacles", r.obstacles, cell.spec.obstacles);
    if (field.empty() && r.pattern != cell.spec.pattern) {
      field = "pattern";
      found = pattern_name(r.pattern);
      wanted = pattern_name(cell.spec.pattern);
    }
    check("trial", r.trial, cell.trial);
    check("config", r.config, config);
    check("seed", r.seed, seed);
    if (!field.empty()) {
      return Status::Error(name + ":" + std::to_string(i + 2) + ": field '" + field +
                           "': " + found + ", but row " + std::to_string(i + 1) + " of shard " +
                           m.shard.str() + " is run " + std::to_string(run) + " (cell " +
                           std::to_string(cell.index) + ", config " + std::to_string(config) +
                           ") with " + field + " " + wanted);
    }
  }
  return Status::Ok();
}

// One shard's vehicles.csv, read line by line.
struct VehicleReader {
  std::string path;
  std::ifstream in;
  int line = 1;
  std::string text;

  bool next() {
    if (!std::getline(in, text)) return false;
    ++line;
    return true;
  }
  Status error(const std::string& why) const {
    return Status::Error(path + ":" + std::to_string(line) + ": " + why);
  }
};

}  // namespace

Status merge_sweep(std::span<const std::string> dirs, const PaperData& paper,
                   const std::string& out_dir, SweepTables* tables) {
  if (dirs.empty()) return Status::Error("no shard directories given");
  std::vector<SweepManifest> manifests(dirs.size());
  for (size_t i = 0; i < dirs.size(); ++i) {
    std::string text;
    const std::string name = in_dir(dirs[i], "manifest.json");
    if (Status s = read_text(name, &text); !s.ok()) return s;
    if (Status s = parse_sweep_manifest(text, name, &manifests[i]); !s.ok()) return s;
    if (i > 0) {
      if (Status s = same_sweep(manifests[0], in_dir(dirs[0], "manifest.json"), manifests[i], name);
          !s.ok()) {
        return s;
      }
    }
  }
  const SweepGrid& grid = manifests[0].grid;
  const int count = manifests[0].shard.count;
  std::vector<int> dir_of_shard(static_cast<size_t>(count), -1);
  for (size_t i = 0; i < dirs.size(); ++i) {
    int& slot = dir_of_shard[static_cast<size_t>(manifests[i].shard.index - 1)];
    if (slot >= 0) {
      return Status::Error("shard " + manifests[i].shard.str() + " is given twice: " +
                           dirs[static_cast<size_t>(slot)] + " and " + dirs[i]);
    }
    slot = static_cast<int>(i);
  }
  for (int k = 0; k < count; ++k) {
    if (dir_of_shard[static_cast<size_t>(k)] < 0) {
      return Status::Error("shard " + std::to_string(k + 1) + "/" + std::to_string(count) +
                           " is missing (" + std::to_string(dirs.size()) + " of " +
                           std::to_string(count) + " shards given)");
    }
  }

  // runs.csv: parsed and checked per shard, then put in run order.
  const auto nconf = static_cast<int64_t>(grid.configs.size());
  std::vector<RunRecord> records(static_cast<size_t>(grid.run_count()));
  for (int k = 0; k < count; ++k) {
    const size_t i = static_cast<size_t>(dir_of_shard[static_cast<size_t>(k)]);
    const std::string name = in_dir(dirs[i], "runs.csv");
    std::string text;
    std::vector<RunRecord> runs;
    if (Status s = read_text(name, &text); !s.ok()) return s;
    if (Status s = parse_runs_csv(text, name, &runs); !s.ok()) return s;
    if (Status s = check_shard_runs(manifests[i], name, runs); !s.ok()) return s;
    for (RunRecord& r : runs) records[static_cast<size_t>(r.run)] = std::move(r);
  }

  OutputFileSet files(out_dir);
  OutputStream* runs_out = nullptr;
  OutputStream* vehicles_out = nullptr;
  if (Status s = files.open_stream("runs.csv", &runs_out); !s.ok()) return s;
  if (Status s = files.open_stream("vehicles.csv", &vehicles_out); !s.ok()) return s;
  std::string text = runs_csv_header();
  for (const RunRecord& r : records) append_runs_csv_row(r, &text);
  runs_out->write(text);

  // vehicles.csv: cell c comes from shard (c mod N) + 1, so reading the shards' files in turn
  // gives grid order; every line is checked to be the vehicle and run expected there.
  std::vector<std::unique_ptr<VehicleReader>> readers;
  const std::string header = vehicles_csv_header();
  for (int k = 0; k < count; ++k) {
    auto reader = std::make_unique<VehicleReader>();
    reader->path =
        in_dir(dirs[static_cast<size_t>(dir_of_shard[static_cast<size_t>(k)])], "vehicles.csv");
    reader->in.open(reader->path, std::ios::binary);
    if (!reader->in) return Status::Error(reader->path + ": cannot open");
    std::string first;
    if (!std::getline(reader->in, first) || first + "\n" != header) {
      return Status::Error(reader->path + ":1: not a vehicles.csv header");
    }
    readers.push_back(std::move(reader));
  }
  vehicles_out->write(header);
  const size_t columns =
      split_csv_line(std::string_view(header).substr(0, header.size() - 1)).size();
  std::string chunk;
  for (int64_t c = 0; c < grid.cell_count(); ++c) {
    VehicleReader& in = *readers[static_cast<size_t>(c % count)];
    const SweepCell cell = sweep_cell(grid, c);
    chunk.clear();
    for (int64_t k = 0; k < nconf; ++k) {
      const int64_t run = c * nconf + k;
      for (int v = 0; v < cell.spec.vehicles; ++v) {
        if (!in.next()) {
          return in.error("ends early: expected vehicle " + std::to_string(v) + " of run " +
                          std::to_string(run));
        }
        const auto fields = split_csv_line(in.text);
        int64_t got_run = -1, got_vehicle = -1;
        if (fields.size() != columns ||
            !csv_int(fields[kVehiclesCsvRunColumn], in.path, in.line, "run", &got_run).ok() ||
            !csv_int(fields[kVehiclesCsvVehicleColumn], in.path, in.line, "vehicle", &got_vehicle)
                 .ok() ||
            got_run != run || got_vehicle != v) {
          return in.error("expected vehicle " + std::to_string(v) + " of run " +
                          std::to_string(run) + ", found '" + in.text + "'");
        }
        chunk += in.text;
        chunk += '\n';
      }
    }
    vehicles_out->write(chunk);
  }
  for (auto& reader : readers) {
    if (reader->next()) return reader->error("more rows than the shard's runs have vehicles");
  }

  SweepManifest merged = manifests[0];
  merged.shard = ShardSpec{};
  if (Status s = add_sweep_reports(&files, merged, records, paper, tables); !s.ok()) return s;
  if (Status s = files.add("manifest.json", sweep_manifest_json(merged)); !s.ok()) return s;
  return files.commit();
}

}  // namespace loopscope
