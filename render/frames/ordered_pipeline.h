#pragma once
// Frames rendered on worker threads and consumed in order (by the video encoder or a PNG
// writer) through a bounded window: at most `max_in_flight` frames exist at once, so a
// long video needs the memory of a few frames, not of the whole clip. The consumer sees
// frame 0, 1, 2, ... whatever the thread count, which keeps the output deterministic.

#include <condition_variable>
#include <functional>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "sim/base/status.h"

namespace loopscope {

// Calls produce(i, &item) for i in [0, count) on `workers` threads and consume(i, item)
// on the calling thread in increasing i. Stops at the first error of either (no further
// frames are started) and returns it. `produce` must be safe to call concurrently for
// different i; `worker` in [0, workers) identifies the thread, for per-thread state.
template <typename Item>
Status run_ordered_pipeline(int count, int workers, int max_in_flight,
                            const std::function<Status(int worker, int index, Item* item)>& produce,
                            const std::function<Status(int index, Item& item)>& consume) {
  if (workers < 1) workers = 1;
  if (max_in_flight < workers) max_in_flight = workers;
  std::mutex mutex;
  std::condition_variable changed;
  std::map<int, Item> ready;
  int next_to_start = 0;    // guarded by mutex
  int next_to_consume = 0;  // guarded by mutex
  bool stop = false;
  Status first_error;

  auto worker_loop = [&](int worker) {
    for (;;) {
      int index;
      {
        std::unique_lock lock(mutex);
        changed.wait(lock, [&] {
          return stop || next_to_start >= count || next_to_start < next_to_consume + max_in_flight;
        });
        if (stop || next_to_start >= count) return;
        index = next_to_start++;
      }
      Item item;
      Status s = produce(worker, index, &item);
      std::lock_guard lock(mutex);
      if (!s.ok()) {
        if (!stop) first_error = s;
        stop = true;
      } else {
        ready.emplace(index, std::move(item));
      }
      changed.notify_all();
    }
  };
  std::vector<std::thread> threads;
  for (int w = 0; w < workers; ++w) threads.emplace_back(worker_loop, w);

  for (int i = 0; i < count; ++i) {
    Item item;
    {
      std::unique_lock lock(mutex);
      changed.wait(lock, [&] { return stop || ready.count(i); });
      if (stop) break;
      item = std::move(ready.at(i));
      ready.erase(i);
    }
    Status s = consume(i, item);
    std::lock_guard lock(mutex);
    ++next_to_consume;
    if (!s.ok()) {
      if (!stop) first_error = s;
      stop = true;
    }
    changed.notify_all();
    if (stop) break;
  }
  {
    std::lock_guard lock(mutex);
    stop = true;
    changed.notify_all();
  }
  for (std::thread& t : threads) t.join();
  return first_error;
}

}  // namespace loopscope
