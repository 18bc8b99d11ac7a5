#include "sim/sweep/runner.h"

#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "sim/base/thread_count.h"
#include "sim/config.h"
#include "sim/engine.h"
#include "sim/scenario.h"

namespace loopscope {

namespace {

std::string cell_name(const SweepGrid& grid, const SweepCell& c) {
  std::string variant;
  const std::vector<std::string> values = grid.variant_values(c.variant);
  for (size_t k = 0; k < values.size(); ++k) variant += ", " + grid.vary[k].key + " " + values[k];
  return "cell (" + std::to_string(c.spec.vehicles) + " vehicles, " +
         std::to_string(c.spec.obstacles) + " obstacles, " + pattern_name(c.spec.pattern) +
         variant + ", trial " + std::to_string(c.trial) + ")";
}

// Hands finished cells to the sink in order. Whoever completes the next cell in line writes
// it and every consecutive cell already waiting; the others just park their result. At most
// one thread is in the sink at a time.
class OrderedDelivery {
 public:
  explicit OrderedDelivery(const CellSink& sink) : sink_(sink) {}

  // Returns false once the sweep should stop (an error anywhere).
  bool deliver(int64_t slot, CellResult&& result) {
    std::unique_lock lock(mutex_);
    if (!status_.ok()) return false;
    pending_.emplace(slot, std::move(result));
    if (delivering_) return true;
    delivering_ = true;
    while (status_.ok()) {
      auto it = pending_.find(next_);
      if (it == pending_.end()) break;
      CellResult ready = std::move(it->second);
      pending_.erase(it);
      lock.unlock();
      Status s = sink_(std::move(ready));
      lock.lock();
      ++next_;
      if (!s.ok()) status_ = s;
    }
    delivering_ = false;
    return status_.ok();
  }

  void fail(Status s) {
    std::lock_guard lock(mutex_);
    if (status_.ok()) status_ = std::move(s);
  }
  bool failed() {
    std::lock_guard lock(mutex_);
    return !status_.ok();
  }
  Status status() {
    std::lock_guard lock(mutex_);
    return status_;
  }

 private:
  const CellSink& sink_;
  std::mutex mutex_;
  std::map<int64_t, CellResult> pending_;
  int64_t next_ = 0;
  bool delivering_ = false;
  Status status_;
};

}  // namespace

Status check_sweep_cells(const Network& network, const SweepGrid& grid, uint64_t seed) {
  Scenario scratch;
  for (int64_t c = 0; c < grid.cell_count(); ++c) {
    const SweepCell cell = sweep_cell(grid, c);
    if (Status s =
            generate_scenario(network, cell.spec, cell_seed(seed, cell.spec, cell.trial), &scratch);
        !s.ok()) {
      return s.prefixed(cell_name(grid, cell) + ": ");
    }
  }
  return Status::Ok();
}

Status run_sweep(const Network& network, const SweepGrid& grid, const SweepRunOptions& options,
                 const CellSink& sink) {
  const ShardSpec shard = options.shard;
  // The cells to run, in grid order; delivery positions index this list.
  std::vector<int64_t> cells;
  const int64_t shard_cells = shard.cells_in(grid.cell_count());
  cells.reserve(static_cast<size_t>(shard_cells));
  for (int64_t slot = 0; slot < shard_cells; ++slot) {
    const int64_t cell = shard.index - 1 + slot * shard.count;
    if (!options.skip_cell || !options.skip_cell(cell)) cells.push_back(cell);
  }
  const auto work = static_cast<int64_t>(cells.size());
  auto stopped = [&] { return options.stop && options.stop->load(std::memory_order_relaxed); };

  OrderedDelivery delivery(sink);
  std::mutex any_order_mutex;  // serializes the sink when options.any_order
  auto deliver = [&](int64_t position, CellResult&& result) {
    if (!options.any_order) return delivery.deliver(position, std::move(result));
    std::lock_guard lock(any_order_mutex);
    if (delivery.failed()) return false;
    if (Status s = sink(std::move(result)); !s.ok()) {
      delivery.fail(std::move(s));
      return false;
    }
    return true;
  };
  std::atomic<int64_t> next_position{0};
  auto worker = [&] {
    Engine engine(network);
    Scenario scenario;
    while (!delivery.failed() && !stopped()) {
      const int64_t position = next_position.fetch_add(1);
      if (position >= work) return;
      CellResult result;
      result.cell = sweep_cell(grid, cells[static_cast<size_t>(position)]);
      result.seed = cell_seed(options.seed, result.cell.spec, result.cell.trial);
      if (Status s = generate_scenario(network, result.cell.spec, result.seed, &scenario);
          !s.ok()) {
        delivery.fail(s.prefixed(cell_name(grid, result.cell) + ": "));
        return;
      }
      result.runs.reserve(grid.configs.size());
      for (int id : grid.configs) {
        if (stopped()) return;  // abandon the cell: only whole cells are delivered
        // The cell's model parameters and mechanisms: the paper's unless the grid says.
        result.runs.push_back(engine.run(scenario, result.cell.settings.config(id)));
        if (options.runs_done) options.runs_done->fetch_add(1, std::memory_order_relaxed);
      }
      if (options.prepare) options.prepare(result);
      if (!deliver(position, std::move(result))) return;
    }
  };

  const int threads = threads_for_items(options.threads, work);
  if (threads == 1) {
    worker();
  } else {
    std::vector<std::jthread> pool;
    pool.reserve(static_cast<size_t>(threads));
    for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  }  // the jthreads join here
  return delivery.status();
}

}  // namespace loopscope
