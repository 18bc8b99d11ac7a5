// The router on a city network: plain Dijkstra against A* with landmarks (sim/landmarks.h),
// on Berlin-Center (../shared/networks/tntp/berlin-center_*, 12,981 nodes, 28,376 links)
// and on a generated 320 x 320 grid (102,400 nodes: its landmark rows are far larger than
// the cache), with 500 excluded nodes per query, as the simulator asks at city scale.
// Counters: settled nodes a query. The Berlin cases skip, saying why, when the shared
// networks are absent.
//
//   build/bench/router_bench [--benchmark_filter=...]

#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>
#include <vector>

#include "bench/bench_network.h"
#include "sim/io/network_files.h"
#include "sim/landmarks.h"
#include "sim/rng.h"
#include "sim/router.h"

namespace loopscope {
namespace {

struct Query {
  int s, d;
  std::vector<int> excluded;
};

struct City {
  Network network;
  Landmarks landmarks, landmarks32, landmarks64;
  std::vector<Query> queries;
  std::string error;
};

void draw_queries(City* c) {
  Rng rng(14);
  const int n = c->network.node_count();
  for (int q = 0; q < 256; ++q) {
    Query query{rng.uniform_int(0, n - 1), rng.uniform_int(0, n - 1), {}};
    for (int k = 0; k < 500; ++k) query.excluded.push_back(rng.uniform_int(0, n - 1));
    c->queries.push_back(std::move(query));
  }
}

const City& grid() {
  static const City city = [] {
    City c;
    c.network = bench_grid_network(320, 320);
    c.landmarks = Landmarks(c.network);
    draw_queries(&c);
    return c;
  }();
  return city;
}

const City& berlin() {
  static const City city = [] {
    City c;
    const std::string path =
        std::string(LOOPSCOPE_SHARED_NETWORKS) + "/tntp/berlin-center_net.tntp";
    if (Status s = load_network(path, &c.network); !s.ok()) {
      c.error = s.message();
      return c;
    }
    c.landmarks = Landmarks(c.network);
    c.landmarks32 = Landmarks(c.network, 32);
    c.landmarks64 = Landmarks(c.network, 64);
    draw_queries(&c);
    return c;
  }();
  return city;
}

void run_queries(benchmark::State& state, const City& c, int landmarks) {
  if (!c.error.empty()) {
    state.SkipWithError(("no Berlin-Center network: " + c.error).c_str());
    return;
  }
  const Landmarks* lm = landmarks == 0    ? nullptr
                        : landmarks == 32 ? &c.landmarks32
                        : landmarks == 64 ? &c.landmarks64
                                          : &c.landmarks;
  Router router(c.network, lm);
  std::vector<int> path;
  size_t q = 0;
  int64_t settled = 0, walked = 0, queries = 0;
  for (auto _ : state) {
    const Query& query = c.queries[q++ % c.queries.size()];
    benchmark::DoNotOptimize(router.shortest_path(query.s, query.d, query.excluded, &path));
    settled += router.last_settled();
    walked += router.last_walked();
    ++queries;
  }
  state.counters["settled"] = static_cast<double>(settled) / static_cast<double>(queries);
  state.counters["walked"] = static_cast<double>(walked) / static_cast<double>(queries);
}

void BM_BerlinDijkstra500Excluded(benchmark::State& state) { run_queries(state, berlin(), 0); }
void BM_BerlinLandmarks500Excluded(benchmark::State& state) {
  run_queries(state, berlin(), static_cast<int>(state.range(0)));
}
BENCHMARK(BM_BerlinDijkstra500Excluded)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BerlinLandmarks500Excluded)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kMicrosecond);

void BM_GridDijkstra500Excluded(benchmark::State& state) { run_queries(state, grid(), 0); }
void BM_GridLandmarks500Excluded(benchmark::State& state) { run_queries(state, grid(), 16); }
BENCHMARK(BM_GridDijkstra500Excluded)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GridLandmarks500Excluded)->Unit(benchmark::kMicrosecond);

void BM_BerlinLandmarkPreprocessing(benchmark::State& state) {
  const City& c = berlin();
  if (!c.error.empty()) {
    state.SkipWithError(("no Berlin-Center network: " + c.error).c_str());
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(Landmarks(c.network).count());
}
BENCHMARK(BM_BerlinLandmarkPreprocessing)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace loopscope

BENCHMARK_MAIN();
