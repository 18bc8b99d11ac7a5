#pragma once
// Clocks the benchmark programs read: wall milliseconds since a moment, and the CPU time of
// the whole process (every thread, llvmpipe's included), which says what a step costs when
// other programs share the machine and wall time says little.

#include <time.h>

#include <chrono>

namespace loopscope {

using BenchClock = std::chrono::steady_clock;

inline double ms_since(BenchClock::time_point start) {
  return std::chrono::duration<double, std::milli>(BenchClock::now() - start).count();
}

inline double process_cpu_ms() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
}

}  // namespace loopscope
