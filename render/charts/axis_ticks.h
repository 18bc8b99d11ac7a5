#pragma once
// "Nice" axis ticks: steps of 1, 5 or 2 times a power of ten, chosen by a light form of
// Wilkinson's extended algorithm (Talbot, Lin and Hanrahan, "An Extension of Wilkinson's
// Algorithm for Positioning Tick Labels on Axes", InfoVis 2010): every candidate step's
// loose range (first tick <= data <= last tick) is scored for simplicity (1 before 5
// before 2, a tick at zero), coverage (little empty axis) and density (near the wanted
// tick count); the best wins. So labels are short round numbers, the axis ends on ticks,
// and 0..312 gets 0, 50, ..., 350 rather than Heckbert's 0, 100, ..., 400.

#include <string>
#include <vector>

namespace loopscope {

struct AxisTicks {
  double lo = 0.0;             // the axis range, from the first tick ...
  double hi = 1.0;             // ... to the last
  double step = 0.2;           // 1, 2 or 5 x 10^k
  std::vector<double> values;  // lo, lo + step, ..., hi (each k * step, so no drift)
  int decimals = 1;            // digits after the point that every label needs
};

// Ticks covering [data_lo, data_hi] with about `target_count` ticks (at least 2).
// An empty or degenerate range (lo == hi) is widened around its value; lo > hi is swapped.
// REQUIRES: finite bounds.
AxisTicks nice_ticks(double data_lo, double data_hi, int target_count = 6);

// A tick label with `decimals` digits after the point, locale-independent; never "-0".
std::string format_tick(double value, int decimals);

}  // namespace loopscope
