// Speed of the paper's experiment (issue 3): the full default sweep, 216 runs (36 cells x 6
// configurations), no traces, on 1 and 2 threads; once computing only, once writing every
// output file. Wall time (UseRealTime): what a user waits for. Figures go in the issue notes,
// never in tests.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "bench/bench_network.h"
#include "sim/sweep/output.h"
#include "sim/sweep/runner.h"

namespace loopscope {
namespace {

void BM_PaperSweepCompute(benchmark::State& state) {
  const SweepGrid grid;  // the paper's
  SweepRunOptions options;
  options.threads = static_cast<int>(state.range(0));
  double travel = 0;
  for (auto _ : state) {
    travel = 0;
    const Status s = run_sweep(bench_default_network(), grid, options, [&](CellResult&& cell) {
      for (const RunMetrics& m : cell.runs) travel += m.mean_travel_s;
      return Status::Ok();
    });
    if (!s.ok()) state.SkipWithError(s.message().c_str());
  }
  state.counters["runs_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * grid.run_count()), benchmark::Counter::kIsRate);
  state.counters["mean_travel_s"] = travel / static_cast<double>(grid.run_count());
}
BENCHMARK(BM_PaperSweepCompute)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_PaperSweepWithOutputs(benchmark::State& state) {
  const SweepGrid grid;
  SweepRunOptions options;
  options.threads = static_cast<int>(state.range(0));
  PaperData paper;
  if (Status s = load_paper_data(std::string(LOOPSCOPE_ASSET_DIR) + "/paper", &paper); !s.ok()) {
    state.SkipWithError(s.message().c_str());
    return;
  }
  const std::string dir =
      (std::filesystem::temp_directory_path() / "loopscope_sweep_bench").string();
  for (auto _ : state) {
    const Status s = write_sweep(bench_default_network(), grid, options, paper, dir, nullptr);
    if (!s.ok()) state.SkipWithError(s.message().c_str());
  }
  state.counters["runs_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * grid.run_count()), benchmark::Counter::kIsRate);
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_PaperSweepWithOutputs)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace loopscope
