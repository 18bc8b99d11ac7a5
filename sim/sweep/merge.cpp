#include "sim/sweep/merge.h"

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "sim/base/csv.h"
#include "sim/base/file_io.h"
#include "sim/base/input_limits.h"
#include "sim/sweep/checkpoint.h"
#include "sim/sweep/manifest.h"
#include "sim/sweep/output.h"
#include "sim/sweep/records.h"

namespace loopscope {

namespace {

std::string in_dir(const std::string& dir, const char* file) {
  return (std::filesystem::path(dir) / file).string();
}

// A shard's manifest.json or runs.csv, whole.
Status read_text(const std::string& path, std::string* text) {
  Status s = read_file(path, limits::kMaxSweepFileBytes, "a sweep file", text);
  if (s.kind() == StatusKind::kIo)
    return Status::IoError(s.message() + " (is this a sweep output directory?)");
  return s;
}

// Checks that a shard's runs.csv holds exactly its runs, in order, as the grid defines them.
Status check_shard_runs(const SweepManifest& m, const std::string& name,
                        const std::vector<RunRecord>& runs) {
  const auto nconf = static_cast<int64_t>(m.grid.configs.size());
  const int64_t expected = m.shard.cells_in(m.grid.cell_count()) * nconf;
  if (static_cast<int64_t>(runs.size()) != expected) {
    return Status::Corrupt(name + ": " + std::to_string(runs.size()) + " runs, but shard " +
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
      return Status::Corrupt(name + ":" + std::to_string(i + 2) + ": field '" + field +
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
    return Status::Corrupt(path + ":" + std::to_string(line) + ": " + why);
  }
};

// A shard folder with a checkpoint but no manifest.json is a shard that was stopped before
// its final files (a cluster task killed at its time limit, cancelled or failed): say that,
// rather than only that manifest.json cannot be read.
Status check_shard_finished(const std::string& dir) {
  std::error_code ec;
  if (std::filesystem::exists(in_dir(dir, "manifest.json"), ec) ||
      !std::filesystem::is_directory(checkpoint_dir(dir), ec)) {
    return Status::Ok();
  }
  return Status::NotFound(dir + ": this shard has not finished (" + checkpoint_dir(dir) +
                          " is there, its final files are not): run its sweep again with the "
                          "same flags and --resume, then merge");
}

// Every shard's manifest, checked to belong to one sweep.
Status read_manifests(std::span<const std::string> dirs, std::vector<SweepManifest>* out) {
  out->assign(dirs.size(), SweepManifest{});
  for (size_t i = 0; i < dirs.size(); ++i) {
    std::string text;
    const std::string name = in_dir(dirs[i], "manifest.json");
    if (Status s = check_shard_finished(dirs[i]); !s.ok()) return s;
    if (Status s = read_text(name, &text); !s.ok()) return s;
    if (Status s = parse_sweep_manifest(text, name, &(*out)[i]); !s.ok()) return s;
    if (i == 0) continue;
    if (Status s = same_sweep((*out)[0], in_dir(dirs[0], "manifest.json"), (*out)[i], name);
        !s.ok()) {
      return s;
    }
  }
  return Status::Ok();
}

// (*dir_of_shard)[k]: the index into dirs of shard k + 1. Each shard exactly once.
Status order_shards(std::span<const std::string> dirs, const std::vector<SweepManifest>& manifests,
                    std::vector<int>* dir_of_shard) {
  const int count = manifests[0].shard.count;
  dir_of_shard->assign(static_cast<size_t>(count), -1);
  for (size_t i = 0; i < dirs.size(); ++i) {
    int& slot = (*dir_of_shard)[static_cast<size_t>(manifests[i].shard.index - 1)];
    if (slot >= 0) {
      return Status::InvalidArgument("shard " + manifests[i].shard.str() + " is given twice: " +
                                     dirs[static_cast<size_t>(slot)] + " and " + dirs[i]);
    }
    slot = static_cast<int>(i);
  }
  for (int k = 0; k < count; ++k) {
    if ((*dir_of_shard)[static_cast<size_t>(k)] < 0) {
      return Status::NotFound("shard " + std::to_string(k + 1) + "/" + std::to_string(count) +
                              " is missing (" + std::to_string(dirs.size()) + " of " +
                              std::to_string(count) + " shards given)");
    }
  }
  return Status::Ok();
}

// runs.csv of every shard, parsed and checked, then put in run order.
Status read_runs(std::span<const std::string> dirs, const std::vector<SweepManifest>& manifests,
                 const std::vector<int>& dir_of_shard, std::vector<RunRecord>* records) {
  records->assign(static_cast<size_t>(manifests[0].grid.run_count()), RunRecord{});
  for (int dir : dir_of_shard) {
    const size_t i = static_cast<size_t>(dir);
    const std::string name = in_dir(dirs[i], "runs.csv");
    std::string text;
    std::vector<RunRecord> runs;
    if (Status s = read_text(name, &text); !s.ok()) return s;
    if (Status s = parse_runs_csv(text, name, manifests[i].grid, &runs); !s.ok()) return s;
    if (Status s = check_shard_runs(manifests[i], name, runs); !s.ok()) return s;
    for (RunRecord& r : runs) (*records)[static_cast<size_t>(r.run)] = std::move(r);
  }
  return Status::Ok();
}

// Opens every shard's vehicles.csv, in shard order, past its header.
Status open_vehicle_readers(std::span<const std::string> dirs, const std::vector<int>& dir_of_shard,
                            std::vector<std::unique_ptr<VehicleReader>>* readers) {
  const std::string header = vehicles_csv_header();
  for (int dir : dir_of_shard) {
    auto reader = std::make_unique<VehicleReader>();
    reader->path = in_dir(dirs[static_cast<size_t>(dir)], "vehicles.csv");
    reader->in.open(reader->path, std::ios::binary);
    if (!reader->in) return read_error(reader->path, errno);
    std::string first;
    if (!std::getline(reader->in, first) || first + "\n" != header) {
      return Status::Corrupt(reader->path + ":1: not a vehicles.csv header");
    }
    readers->push_back(std::move(reader));
  }
  return Status::Ok();
}

// vehicles.csv: cell c comes from shard (c mod N) + 1, so reading the shards' files in turn
// gives grid order; every line is checked to be the vehicle and run expected there.
Status copy_vehicles(const SweepGrid& grid, std::vector<std::unique_ptr<VehicleReader>>& readers,
                     OutputStream* out) {
  const std::string header = vehicles_csv_header();
  out->write(header);
  const size_t columns =
      split_csv_line(std::string_view(header).substr(0, header.size() - 1)).size();
  const auto nconf = static_cast<int64_t>(grid.configs.size());
  const auto count = static_cast<int64_t>(readers.size());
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
    out->write(chunk);
  }
  for (auto& reader : readers) {
    if (reader->next()) return reader->error("more rows than the shard's runs have vehicles");
  }
  return Status::Ok();
}

}  // namespace

Status merge_sweep(std::span<const std::string> dirs, const PaperData& paper,
                   const std::string& out_dir, SweepTables* tables) {
  if (dirs.empty()) return Status::InvalidArgument("no shard directories given");
  std::vector<SweepManifest> manifests;
  if (Status s = read_manifests(dirs, &manifests); !s.ok()) return s;
  std::vector<int> dir_of_shard;
  if (Status s = order_shards(dirs, manifests, &dir_of_shard); !s.ok()) return s;
  std::vector<RunRecord> records;
  if (Status s = read_runs(dirs, manifests, dir_of_shard, &records); !s.ok()) return s;
  std::vector<std::unique_ptr<VehicleReader>> readers;
  if (Status s = open_vehicle_readers(dirs, dir_of_shard, &readers); !s.ok()) return s;

  OutputFileSet files(out_dir);
  OutputStream* runs_out = nullptr;
  OutputStream* vehicles_out = nullptr;
  if (Status s = files.open_stream("runs.csv", &runs_out); !s.ok()) return s;
  if (Status s = files.open_stream("vehicles.csv", &vehicles_out); !s.ok()) return s;
  const SweepGrid& grid = manifests[0].grid;
  std::string text = runs_csv_header(grid);
  RunCommandLines commands(grid);
  for (const RunRecord& r : records) append_runs_csv_row(commands, r, &text);
  runs_out->write(text);
  if (Status s = copy_vehicles(manifests[0].grid, readers, vehicles_out); !s.ok()) return s;

  SweepManifest merged = manifests[0];
  merged.shard = ShardSpec{};
  if (Status s = add_sweep_reports(&files, merged, records, paper, tables); !s.ok()) return s;
  if (Status s = files.add("manifest.json", sweep_manifest_json(merged)); !s.ok()) return s;
  return files.commit();
}

}  // namespace loopscope
