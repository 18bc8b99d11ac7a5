#pragma once
// How many threads a --threads option means, for every command and layer alike: the sweep
// runner (sim/sweep), run, replay verify and the render commands (cli).

#include <cstdint>

namespace loopscope {

// The machine's cores as the standard library reports them; at least 1 (it may report 0).
int core_count();

// What a --threads option asks for: `requested`, or one per core when it is 0 or less.
int threads_or_cores(int requested);

// threads_or_cores(requested), but no more threads than `items` of independent work (and at
// least 1): a sweep of 3 cells runs on 3 threads, whatever --threads says.
int threads_for_items(int requested, int64_t items);

}  // namespace loopscope
