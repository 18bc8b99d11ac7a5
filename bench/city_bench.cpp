// City-scale figures for issue 14 (README.md "Benchmarks"), one line each, with the peak
// resident set size after each step:
//  - network load time: Berlin-Center (TNTP, ../shared/networks) and a generated
//    320 x 320 grid (102,400 nodes; the network `loopscope network generate --grid 320x320`
//    writes) written to temporary JSON and GraphML files and read back;
//  - network info time: strongly connected components and the west-east free-flow trips
//    (sim/boundary_trips.h), as `network info` computes them, also on a 180 x 180 grid
//    (32,400 nodes: issue 14's "30,000+ nodes in < 2 s");
//  - the router: settled nodes and time a query, plain Dijkstra against bidirectional A*
//    with landmarks (exact: the paths are compared), 500 excluded nodes per query, between
//    random nodes and, where the network has zones, between zones (an od run's queries);
//  - first plan: N vehicles' first routes (no exclusions), over the threads, landmarks
//    shared;
//  - whole runs: Configs 4 and 6 with R vehicles (--run-vehicles; od trips from the trip
//    table where the network has one, else random) and 500 obstacles on --threads route
//    threads (as `run --threads`; default 2), horizon --horizon S
//    (25,000 s: Config 6 finishes over 90% of Berlin-Center's 100,000 trips by then): the
//    time, the share of trips finished and the peak RSS.
// A plain program, not Google Benchmark: each step runs once or a fixed number of times.
//
//   build/bench/city_bench [--vehicles N] [--queries Q] [--threads T] [--run-vehicles R]
//                          [--horizon S] [--shared DIR]
// (--shared: where ../shared/networks is, when not where the build was configured to look)

#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "bench/bench_network.h"
#include "sim/boundary_trips.h"
#include "sim/components.h"
#include "sim/config.h"
#include "sim/engine.h"
#include "sim/io/graphml.h"
#include "sim/io/network_files.h"
#include "sim/io/network_json.h"
#include "sim/landmarks.h"
#include "sim/rng.h"
#include "sim/router.h"
#include "sim/scenario.h"

namespace loopscope {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: KiB
}

struct Args {
  int vehicles = 100000;
  int queries = 200;
  int threads = 2;
  int run_vehicles = 10000;
  double horizon_s = 25000;
  std::string shared = LOOPSCOPE_SHARED_NETWORKS;
};

void info_step(const std::string& name, const Network& g, int threads) {
  const auto start = Clock::now();
  const Components c = strongly_connected_components(g);
  const BoundaryTrips t = boundary_trips(g, west_nodes(g), east_nodes(g), threads);
  std::printf(
      "%-14s network info     %8.3f s  (%d components, %d pairs, %d unreachable)  "
      "peak RSS %.0f MiB\n",
      name.c_str(), seconds_since(start), c.count(), t.pairs, t.unreachable, peak_rss_mib());
}

struct RouterQuery {
  int s, d;
  std::vector<int> excluded;
};

// Plain Dijkstra against the landmarks' search on the same queries, paths compared.
void compare_routers(const std::string& label, const Network& g, const Landmarks& landmarks,
                     const std::vector<RouterQuery>& q) {
  Router plain(g), alt(g, &landmarks);
  std::vector<std::vector<int>> reference(q.size());
  int64_t plain_settled = 0, alt_settled = 0, alt_walked = 0;
  auto start = Clock::now();
  for (size_t k = 0; k < q.size(); ++k) {
    plain.shortest_path(q[k].s, q[k].d, q[k].excluded, &reference[k]);
    plain_settled += plain.last_settled();
  }
  const double plain_s = seconds_since(start);
  std::vector<int> path;
  int differ = 0;
  start = Clock::now();
  for (size_t k = 0; k < q.size(); ++k) {
    alt.shortest_path(q[k].s, q[k].d, q[k].excluded, &path);
    alt_settled += alt.last_settled();
    alt_walked += alt.last_walked();
    differ += path != reference[k];
  }
  const double alt_s = seconds_since(start);
  const double n = static_cast<double>(q.size());
  std::printf(
      "%-20s router, 500 excluded: Dijkstra %.0f settled %.3f ms; landmarks %.0f "
      "settled (and %.0f walked along chains) %.3f ms; %.1fx fewer, %.1fx faster; %d paths "
      "differ\n",
      label.c_str(), static_cast<double>(plain_settled) / n, 1e3 * plain_s / n,
      static_cast<double>(alt_settled) / n, static_cast<double>(alt_walked) / n, 1e3 * alt_s / n,
      static_cast<double>(plain_settled) / static_cast<double>(alt_settled), plain_s / alt_s,
      differ);
}

// Random pairs of the largest component's nodes; on a network with zones also random pairs
// of the zones trips join (what an od run asks), 500 excluded nodes each.
void router_step(const std::string& name, const Network& g, const Landmarks& landmarks,
                 int queries) {
  const std::vector<int> inside = largest_component_nodes(g);
  Rng rng(14);
  const auto pick = [&](const std::vector<int>& from) {
    return from[static_cast<size_t>(rng.uniform_int(0, static_cast<int>(from.size()) - 1))];
  };
  const auto make = [&](const std::vector<int>& ends) {
    std::vector<RouterQuery> q;
    for (int k = 0; k < queries; ++k) {
      RouterQuery one{pick(ends), pick(ends), {}};
      for (int e = 0; e < 500; ++e) one.excluded.push_back(pick(inside));
      q.push_back(std::move(one));
    }
    return q;
  };
  compare_routers(name, g, landmarks, make(inside));
  if (!g.has_no_through()) return;
  std::vector<int> zones;
  const std::vector<char> endpoints = trip_endpoint_flags(g);
  for (int v = 0; v < g.node_count(); ++v) {
    if (endpoints[static_cast<size_t>(v)] && g.no_through(v)) zones.push_back(v);
  }
  if (!zones.empty()) compare_routers(name + " zones", g, landmarks, make(zones));
}

void first_plan_step(const std::string& name, const Network& g, const Landmarks& landmarks,
                     int vehicles, int threads) {
  const std::vector<int> inside = largest_component_nodes(g);
  Rng rng(15);
  std::vector<std::pair<int, int>> trips;
  for (int v = 0; v < vehicles; ++v) {
    const auto pick = [&] {
      return inside[static_cast<size_t>(rng.uniform_int(0, static_cast<int>(inside.size()) - 1))];
    };
    trips.push_back({pick(), pick()});
  }
  std::atomic<size_t> next{0};
  std::atomic<int64_t> nodes{0};
  const auto work = [&] {
    Router router(g, &landmarks);
    std::vector<int> path;
    int64_t mine = 0;
    for (size_t k = next++; k < trips.size(); k = next++) {
      router.shortest_path(trips[k].first, trips[k].second, {}, &path);
      mine += static_cast<int64_t>(path.size());
    }
    nodes += mine;
  };
  const auto start = Clock::now();
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  std::printf(
      "%-14s first plan       %8.3f s  (%d vehicles, %d threads, %.0f nodes a route)  "
      "peak RSS %.0f MiB\n",
      name.c_str(), seconds_since(start), vehicles, threads,
      static_cast<double>(nodes.load()) / vehicles, peak_rss_mib());
}

void run_step(const std::string& name, const Network& g, int vehicles, double horizon_s,
              int threads) {
  ScenarioSpec spec;
  spec.vehicles = vehicles;
  spec.obstacles = 500;
  spec.pattern = g.demand().empty() ? Pattern::kRandom : Pattern::kOd;
  Scenario scenario;
  auto start = Clock::now();
  if (Status s = generate_scenario(g, spec, cell_seed(1, spec, 0), &scenario); !s.ok()) {
    std::printf("%-14s run skipped: %s\n", name.c_str(), s.message().c_str());
    return;
  }
  std::printf("%-14s draw (%s)        %8.3f s  (%d vehicles, 500 obstacles)\n", name.c_str(),
              pattern_name(spec.pattern), seconds_since(start), vehicles);
  Engine engine(g, threads);  // as `run --threads` plans ahead
  for (int id : {4, 6}) {
    Config config = config_by_id(id);
    config.horizon_s = horizon_s;
    start = Clock::now();
    const RunMetrics m = engine.run(scenario, config);
    std::printf(
        "%-14s run Config %d     %8.3f s  (%.1f%% finished, %.2f recalculations a vehicle)  "
        "peak RSS %.0f MiB\n",
        name.c_str(), id, seconds_since(start), 100.0 * m.success_rate, m.mean_recalculations,
        peak_rss_mib());
  }
}

void city(const std::string& name, const std::string& path, const Args& args) {
  Network g;
  auto start = Clock::now();
  if (Status s = load_network(path, &g); !s.ok()) {
    std::printf("%-14s skipped: %s\n", name.c_str(), s.message().c_str());
    return;
  }
  std::printf("%-14s network load     %8.3f s  (%d nodes, %d arcs)  peak RSS %.0f MiB\n",
              name.c_str(), seconds_since(start), g.node_count(), g.arc_count(), peak_rss_mib());
  info_step(name, g, args.threads);
  start = Clock::now();
  const Landmarks landmarks(g);
  std::printf("%-14s landmarks        %8.3f s  (%d)  peak RSS %.0f MiB\n", name.c_str(),
              seconds_since(start), landmarks.count(), peak_rss_mib());
  router_step(name, g, landmarks, args.queries);
  first_plan_step(name, g, landmarks, args.vehicles, args.threads);
  if (args.run_vehicles > 0) run_step(name, g, args.run_vehicles, args.horizon_s, args.threads);
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    const int value = std::atoi(argv[i + 1]);
    if (flag == "--vehicles") a.vehicles = value;
    if (flag == "--queries") a.queries = value;
    if (flag == "--threads") a.threads = value;
    if (flag == "--run-vehicles") a.run_vehicles = value;
    if (flag == "--horizon") a.horizon_s = std::atof(argv[i + 1]);
    if (flag == "--shared") a.shared = argv[i + 1];
  }
  return a;
}

std::string temporary(const std::string& extension) {
  return (std::filesystem::temp_directory_path() /
          ("city_bench_" + std::to_string(::getpid()) + extension))
      .string();
}

// Loading alone, from a file written for it (then removed).
void load_step(const std::string& name, const Network& g, const std::string& path) {
  const Status saved = path.ends_with(".json") ? save_network_json(g, path) : save_graphml(g, path);
  if (!saved.ok()) {
    std::printf("%-14s %s\n", name.c_str(), saved.message().c_str());
    return;
  }
  Network back;
  const auto start = Clock::now();
  const Status s = load_network(path, &back);
  std::printf("%-14s network load     %8.3f s  (%s, %d nodes)  peak RSS %.0f MiB\n", name.c_str(),
              seconds_since(start), s.ok() ? path.substr(path.rfind('.')).c_str() : "failed",
              back.node_count(), peak_rss_mib());
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace loopscope

int main(int argc, char** argv) {
  using namespace loopscope;
  const Args args = parse(argc, argv);
  city("berlin-center", args.shared + "/tntp/berlin-center_net.tntp", args);
  info_step("grid180x180", bench_grid_network(180, 180), args.threads);
  const std::string json = temporary(".json");
  const Network grid = bench_grid_network(320, 320);
  if (Status s = save_network_json(grid, json); !s.ok()) {
    std::printf("grid320x320: %s\n", s.message().c_str());
    return 1;
  }
  city("grid320x320", json, args);
  std::filesystem::remove(json);
  load_step("grid320x320", grid, temporary(".graphml"));
  return 0;
}
