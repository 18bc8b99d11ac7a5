#pragma once
// Shared by the sweep tests: the default network, the paper's data, small grids, scratch
// directories and file helpers.

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/io/network_files.h"
#include "sim/sweep/grid.h"
#include "sim/sweep/paper_data.h"
#include "sim/sweep/runner.h"

namespace loopscope::testing {

// Every file a finished sweep leaves in its folder, sorted (and nothing else: no .tmp).
inline const std::vector<std::string> kWholeFiles = {
    "manifest.json", "paper-comparison.md", "runs.csv",   "summary.csv", "summary.md",
    "table1.csv",    "table1.md",           "table1.tex", "vehicles.csv"};

inline const Network& sweep_network() {
  static const Network network = [] {
    Network g;
    const Status s =
        load_network(std::string(LOOPSCOPE_ASSET_DIR) + "/networks/paper86.graphml", &g);
    if (!s.ok()) throw std::runtime_error(s.message());
    return g;
  }();
  return network;
}

inline const PaperData& paper_data() {
  static const PaperData data = [] {
    PaperData d;
    const Status s = load_paper_data(std::string(LOOPSCOPE_ASSET_DIR) + "/paper", &d);
    if (!s.ok()) throw std::runtime_error(s.message());
    return d;
  }();
  return data;
}

inline SweepRunOptions run_options(uint64_t seed, int threads, ShardSpec shard = {},
                                   std::atomic<int64_t>* runs_done = nullptr) {
  SweepRunOptions o;
  o.seed = seed;
  o.threads = threads;
  o.shard = shard;
  o.runs_done = runs_done;
  return o;
}

// 2 vehicle counts x 1 obstacle count x 2 patterns x 2 trials = 8 cells, 48 runs.
inline SweepGrid small_grid() {
  SweepGrid g;
  g.vehicles = {5, 12};
  g.obstacles = {4};
  g.trials = 2;
  return g;
}

inline std::filesystem::path scratch_root() {
  return std::filesystem::temp_directory_path() / ("loopscope_sweep_" + std::to_string(::getpid()));
}

// Removes this process's scratch directories when the test program exits.
struct ScratchCleanup {
  ~ScratchCleanup() {
    std::error_code ec;
    std::filesystem::remove_all(scratch_root(), ec);
  }
};
inline ScratchCleanup scratch_cleanup;

inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = scratch_root() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir.parent_path());
  return dir;
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// File names in a directory, sorted.
inline std::vector<std::string> files_in(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  if (!std::filesystem::exists(dir)) return names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace loopscope::testing
