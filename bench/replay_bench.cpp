// Speed of the replay library (issue 4): loading a trace of at least a million events
// (parse, check, index) and the state-at-t query for the paper's 55 vehicles. Figures go
// in the issue notes, never in tests. Built as its own program, replay_bench
// (replay/CMakeLists.txt).

#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

#include <nlohmann/json.hpp>

#include "bench/bench_network.h"
#include "replay/line_reader.h"
#include "replay/state.h"
#include "replay/timeline.h"
#include "replay/trace_reader.h"
#include "sim/engine.h"
#include "sim/io/trace_writer.h"

namespace loopscope {
namespace {

std::string temp_trace(const std::string& name) {
  return (std::filesystem::temp_directory_path() / name).string();
}

// Writes a Config 4 left-right trace of `vehicles` vehicles; returns its event count.
int64_t write_trace(int vehicles, const std::string& path) {
  ScenarioSpec spec;
  spec.vehicles = vehicles;
  Scenario s;
  if (!generate_scenario(bench_default_network(), spec, cell_seed(1, spec, 0), &s).ok()) return 0;
  const Config c = config_by_id(4);
  TraceWriter writer(path);
  if (!writer.begin(bench_default_network(), s, c, {}).ok()) return 0;
  Engine engine(bench_default_network());
  const RunMetrics m = engine.run(s, c, &writer);
  if (!writer.commit(m).ok()) return 0;
  TraceReader reader;
  if (!reader.open(path).ok()) return 0;
  TraceEventLine e;
  while (reader.next(&e)) {
  }
  return reader.event_count();
}

// A trace of at least a million events, written once.
const std::string& million_event_trace() {
  static const std::string path = [] {
    const std::string p = temp_trace("loopscope_replay_bench_1m.jsonl");
    for (int vehicles = 5000;; vehicles += vehicles / 5) {
      if (write_trace(vehicles, p) >= 1000000) break;
    }
    return p;
  }();
  return path;
}

const std::string& paper_trace() {
  static const std::string path = [] {
    const std::string p = temp_trace("loopscope_replay_bench_55.jsonl");
    write_trace(55, p);
    return p;
  }();
  return path;
}

void report_load(benchmark::State& state, const std::string& path, int64_t events) {
  state.counters["events"] = static_cast<double>(events);
  state.counters["events_per_s"] = benchmark::Counter(
      static_cast<double>(events), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["MB_per_s"] =
      benchmark::Counter(static_cast<double>(std::filesystem::file_size(path)) / 1e6,
                         benchmark::Counter::kIsIterationInvariantRate);
}

// Read and check every line (no index).
void BM_ReadTrace1M(benchmark::State& state) {
  const std::string& path = million_event_trace();
  int64_t events = 0;
  for (auto _ : state) {
    TraceReader reader;
    if (!reader.open(path).ok()) state.SkipWithError("cannot open the trace");
    TraceEventLine e;
    while (reader.next(&e)) benchmark::DoNotOptimize(e.event.t);
    if (!reader.status().ok()) state.SkipWithError(reader.status().message().c_str());
    events = reader.event_count();
  }
  report_load(state, path, events);
}
BENCHMARK(BM_ReadTrace1M)->Unit(benchmark::kMillisecond)->UseRealTime();

// The baseline the hand-written event parser is measured against: an nlohmann DOM per
// line, nothing checked.
void BM_NlohmannDomPerLine1M(benchmark::State& state) {
  const std::string& path = million_event_trace();
  int64_t lines = 0;
  for (auto _ : state) {
    LineReader reader;
    if (!reader.open(path).ok()) state.SkipWithError("cannot open the trace");
    std::string_view line;
    lines = 0;
    while (reader.next(&line)) {
      nlohmann::json j = nlohmann::json::parse(line.begin(), line.end());
      benchmark::DoNotOptimize(j);
      ++lines;
    }
  }
  report_load(state, path, lines - 2);  // less the header and summary
}
BENCHMARK(BM_NlohmannDomPerLine1M)->Unit(benchmark::kMillisecond)->UseRealTime();

// Read, check and index: Timeline::load, what every replay query starts with.
void BM_LoadTimeline1M(benchmark::State& state) {
  const std::string& path = million_event_trace();
  int64_t events = 0;
  int vehicles = 0;
  for (auto _ : state) {
    Timeline t;
    if (Status s = Timeline::load(path, &t); !s.ok()) state.SkipWithError(s.message().c_str());
    events = t.event_count();
    vehicles = t.vehicle_count();
    benchmark::DoNotOptimize(t);
  }
  state.counters["vehicles"] = vehicles;
  report_load(state, path, events);
}
BENCHMARK(BM_LoadTimeline1M)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_LoadTimeline55(benchmark::State& state) {
  const std::string& path = paper_trace();
  int64_t events = 0;
  for (auto _ : state) {
    Timeline t;
    if (Status s = Timeline::load(path, &t); !s.ok()) state.SkipWithError(s.message().c_str());
    events = t.event_count();
    benchmark::DoNotOptimize(t);
  }
  report_load(state, path, events);
}
BENCHMARK(BM_LoadTimeline55)->Unit(benchmark::kMicrosecond);

// Every vehicle's state at a random t of the run, into a reused TraceState.
void BM_StateAt55(benchmark::State& state) {
  Timeline t;
  if (Status s = Timeline::load(paper_trace(), &t); !s.ok()) {
    state.SkipWithError(s.message().c_str());
    return;
  }
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> when(0.0, t.end_s());
  std::vector<double> times(4096);
  for (double& x : times) x = when(rng);
  TraceState st;
  size_t k = 0;
  for (auto _ : state) {
    state_at(t, times[k++ & 4095], &st);
    benchmark::DoNotOptimize(st.vehicles.data());
  }
  state.counters["vehicles"] = t.vehicle_count();
  state.counters["events"] = static_cast<double>(t.event_count());
}
BENCHMARK(BM_StateAt55)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace loopscope
