#pragma once
// Shared fixtures for the replay tests: traces written by the engine into a scratch
// folder, the committed fixture traces, and the paper's default network and draws.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sim/engine.h"
#include "sim/io/network_files.h"
#include "sim/io/network_generator.h"
#include "sim/io/trace_writer.h"
#include "tests/sim/test_support.h"

namespace loopscope::testing {

// This process's scratch folder, removed when the process ends: ctest runs every test in a
// process of its own, and each would otherwise leave a folder in the build tree.
inline const std::filesystem::path& scratch_dir() {
  struct Folder {
    std::filesystem::path path;
    ~Folder() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Folder folder{std::filesystem::path(LOOPSCOPE_TEST_BUILD_DIR) /
                             ("replay_scratch_" + std::to_string(::getpid()))};
  return folder.path;
}

inline std::string scratch_path(const std::string& name) {
  std::filesystem::create_directories(scratch_dir());
  return (scratch_dir() / name).string();
}

inline std::string fixture(const std::string& name) {
  return std::string(LOOPSCOPE_TEST_DATA) + "/traces/" + name;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Runs `scenario` under `config` and writes its trace to `path`; the engine may also
// report its own state at `sample_times` to `sampler`.
inline RunMetrics write_trace(const Network& g, const Scenario& scenario, const Config& config,
                              const std::string& path, bool receive_events = true,
                              std::span<const double> sample_times = {},
                              const StateSampler& sampler = nullptr) {
  TraceWriterOptions options;
  options.receive_events = receive_events;
  TraceWriter writer(path, options);
  TraceHeaderInfo info;
  info.seed = 1;
  if (!writer.begin(g, scenario, config, info).ok()) return {};
  Engine engine(g);
  const RunMetrics m = sampler ? engine.run(scenario, config, &writer, sample_times, sampler)
                               : engine.run(scenario, config, &writer);
  if (!writer.commit(m).ok()) return {};
  return m;
}

// One vehicle S -> D departing at 0, obstacles on A and B (tests/sim/test_support.h).
inline Scenario loop_scenario() {
  Scenario s;
  s.vehicles = {{kLoopS, kLoopD, 0.0}};
  s.obstacles = {{kLoopA}, {kLoopB}};
  return s;
}

// The default network: the shipped file when there is one, else the generator's.
inline const Network& default_network() {
  static const Network network = [] {
    Network g;
    if (!load_network(std::string(LOOPSCOPE_ASSET_DIR) + "/networks/paper86.graphml", &g).ok()) {
      g = generate_network();
    }
    return g;
  }();
  return network;
}

inline Scenario paper_draw(int vehicles, int obstacles, Pattern pattern, int trial) {
  ScenarioSpec spec;
  spec.vehicles = vehicles;
  spec.obstacles = obstacles;
  spec.pattern = pattern;
  Scenario s;
  generate_scenario(default_network(), spec, cell_seed(1, spec, trial), &s);
  return s;
}

}  // namespace loopscope::testing
