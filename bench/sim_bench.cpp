// Speed of the simulator core (issue 2): one 55-vehicle, 20-obstacle left-right run
// per configuration on the default network, with and without writing the trace, and
// Dijkstra on the default network. Figures go in the issue notes, never in tests.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "bench/bench_network.h"
#include "sim/engine.h"
#include "sim/io/trace_writer.h"
#include "sim/router.h"

namespace loopscope {
namespace {

Scenario paper_scenario(uint64_t trial) {
  ScenarioSpec spec;  // 55 vehicles, 20 obstacles, left-right
  Scenario s;
  generate_scenario(bench_default_network(), spec, cell_seed(1, spec, static_cast<int>(trial)), &s);
  return s;
}

void BM_RunNoTrace(benchmark::State& state) {
  const Config config = config_by_id(static_cast<int>(state.range(0)));
  const Scenario scenario = paper_scenario(0);
  Engine engine(bench_default_network());
  double recalcs = 0;
  for (auto _ : state) {
    RunMetrics m = engine.run(scenario, config);
    recalcs = m.mean_recalculations;
    benchmark::DoNotOptimize(m);
  }
  state.counters["recalc_per_vehicle"] = recalcs;
  state.SetLabel(config.name);
}
BENCHMARK(BM_RunNoTrace)->DenseRange(1, 6)->Unit(benchmark::kMicrosecond);

void BM_RunWithTrace(benchmark::State& state) {
  const Config config = config_by_id(static_cast<int>(state.range(0)));
  const Scenario scenario = paper_scenario(0);
  Engine engine(bench_default_network());
  const std::string path =
      (std::filesystem::temp_directory_path() / "loopscope_bench_trace.jsonl").string();
  int64_t bytes = 0;
  for (auto _ : state) {
    TraceWriter writer(path);
    writer.begin(bench_default_network(), scenario, config, {});
    RunMetrics m = engine.run(scenario, config, &writer);
    writer.commit(m);
    bytes = static_cast<int64_t>(std::filesystem::file_size(path));
  }
  state.SetBytesProcessed(state.iterations() * bytes);
  state.SetLabel(config.name);
  std::remove(path.c_str());
}
BENCHMARK(BM_RunWithTrace)->DenseRange(1, 6)->Unit(benchmark::kMicrosecond);

void BM_Dijkstra(benchmark::State& state) {
  const Network& g = bench_default_network();
  Router router(g);
  std::vector<int> path;
  int s = 0;
  for (auto _ : state) {
    // West column to east column, cycling through the pairs.
    const int from = s % 9, to = g.node_count() - 1 - (s / 9) % 9;
    benchmark::DoNotOptimize(router.shortest_path(from, to, {}, &path));
    ++s;
  }
}
BENCHMARK(BM_Dijkstra);

}  // namespace
}  // namespace loopscope
