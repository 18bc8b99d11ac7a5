#pragma once
// The event-driven simulator: docs/model.md's rules, exactly, in continuous time.
// An Engine owns a Router and its queue and vehicle buffers; reuse one per thread to
// run many scenarios without allocating. Runs are pure functions of their inputs.

#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "sim/config.h"
#include "sim/event.h"
#include "sim/metrics.h"
#include "sim/network.h"
#include "sim/scenario.h"
#include "sim/vehicle_snapshot.h"

namespace loopscope {

// Called at each requested sample time t, after every event with time <= t, with every
// vehicle as the engine holds it (what replay's state at t must match).
using StateSampler = std::function<void(double t, std::span<const VehicleSnapshot> vehicles)>;

class Engine {
 public:
  // "network" must outlive the Engine. `route_threads`: how many threads the recalculations
  // one report causes are planned on (they are independent; the events and results are the
  // same on any number). Sweeps run one Engine per thread and keep 1.
  explicit Engine(const Network& network, int route_threads = 1);
  ~Engine();
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  // Plays `scenario` under `config` and reports every event to `sink` (may be null).
  // REQUIRES: the scenario's nodes index into the network, and each destination is
  // reachable from its source (generate_scenario guarantees both).
  RunMetrics run(const Scenario& scenario, const Config& config, EventSink* sink = nullptr);
  // The same run, also reporting the vehicles' state at each of `sample_times`
  // (ascending; times past the end of the run see the final state).
  RunMetrics run(const Scenario& scenario, const Config& config, EventSink* sink,
                 std::span<const double> sample_times, const StateSampler& sampler);

  // Under the paper's channel and memory rules the vehicles' memories share the run's
  // reports (sim/broadcast_memory.h; on by default); off, each keeps a VehicleMemory of its
  // own, as under other rules. The events and results are the same either way (tested).
  void share_broadcast_memory(bool on);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Convenience for one run.
RunMetrics simulate(const Network& network, const Scenario& scenario, const Config& config,
                    EventSink* sink = nullptr);

}  // namespace loopscope
