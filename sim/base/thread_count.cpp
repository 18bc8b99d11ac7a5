#include "sim/base/thread_count.h"

#include <algorithm>
#include <thread>

namespace loopscope {

int core_count() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

int threads_or_cores(int requested) { return requested > 0 ? requested : core_count(); }

int threads_for_items(int requested, int64_t items) {
  const int threads = threads_or_cores(requested);
  if (items < threads) return static_cast<int>(std::max<int64_t>(1, items));
  return threads;
}

}  // namespace loopscope
