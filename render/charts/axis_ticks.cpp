#include "render/charts/axis_ticks.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <charconv>
#include <cmath>
#include <limits>

namespace loopscope {

namespace {

// The step mantissas, simplest first (Talbot et al.'s Q, without 2.5, 4 and 3).
constexpr std::array<double, 3> kMantissas = {1.0, 5.0, 2.0};
// Their weights for simplicity, coverage, density (legibility is the same for all here).
constexpr double kSimplicityWeight = 0.25;
constexpr double kCoverageWeight = 0.2;
constexpr double kDensityWeight = 0.5;

struct Candidate {
  double step = 0.0;
  double first = 0.0;  // tick indices: tick k is k * step
  double last = 0.0;
  double score = -std::numeric_limits<double>::infinity();
};

// The slack keeps a bound that is already a multiple of the step from adding a tick.
double first_index(double lo, double step) { return std::floor(lo / step + 1e-9); }
double last_index(double hi, double step) { return std::ceil(hi / step - 1e-9); }

double score(double lo, double hi, int target, size_t mantissa, const Candidate& c) {
  const double axis_lo = c.first * c.step, axis_hi = c.last * c.step;
  const double ticks = c.last - c.first + 1.0;
  const bool has_zero = c.first <= 0.0 && c.last >= 0.0;
  const double simplicity =
      1.0 - static_cast<double>(mantissa) / (kMantissas.size() - 1) + (has_zero ? 1.0 : 0.0);
  const double span = 0.1 * (hi - lo);
  const double coverage =
      1.0 -
      0.5 * ((hi - axis_hi) * (hi - axis_hi) + (lo - axis_lo) * (lo - axis_lo)) / (span * span);
  const double density_have = (ticks - 1.0) / (axis_hi - axis_lo);
  const double density_want = (target - 1.0) / (std::max(axis_hi, hi) - std::min(axis_lo, lo));
  const double density = 2.0 - std::max(density_have / density_want, density_want / density_have);
  return kSimplicityWeight * simplicity + kCoverageWeight * coverage + kDensityWeight * density;
}

}  // namespace

AxisTicks nice_ticks(double data_lo, double data_hi, int target_count) {
  assert(std::isfinite(data_lo) && std::isfinite(data_hi) && "axis bounds must be finite");
  if (data_lo > data_hi) std::swap(data_lo, data_hi);
  if (data_hi - data_lo <= 1e-12 * std::max(std::abs(data_lo), std::abs(data_hi))) {
    // One value (or none): a range of a tenth of it each side, or of 1 around zero.
    const double pad = data_lo == 0.0 ? 1.0 : 0.1 * std::abs(data_lo);
    data_lo -= pad;
    data_hi += pad;
  }
  target_count = std::max(target_count, 2);

  // Steps from a hundredth of the range to the range itself cover every sensible count.
  const double top_exponent = std::ceil(std::log10(data_hi - data_lo));
  Candidate best;
  for (double e = top_exponent - 3.0; e <= top_exponent; e += 1.0) {
    const double power = std::pow(10.0, e);
    for (size_t m = 0; m < kMantissas.size(); ++m) {
      Candidate c;
      c.step = kMantissas[m] * power;
      c.first = first_index(data_lo, c.step);
      c.last = last_index(data_hi, c.step);
      const double ticks = c.last - c.first + 1.0;
      if (ticks < 2.0 || ticks > target_count + 4.0) continue;  // no crowded axis
      c.score = score(data_lo, data_hi, target_count, m, c);
      if (c.score > best.score) best = c;
    }
  }
  assert(best.step > 0.0 && "some step always fits");

  AxisTicks t;
  t.step = best.step;
  // Tick k is k * step: integers index the ticks, so 0.1 + 0.2 drift cannot creep in.
  for (double k = best.first; k <= best.last; k += 1.0) {
    const double v = k * best.step;
    t.values.push_back(v == 0.0 ? 0.0 : v);  // no -0
  }
  t.lo = t.values.front();
  t.hi = t.values.back();
  t.decimals = std::max(0, static_cast<int>(-std::floor(std::log10(best.step) + 1e-9)));
  return t;
}

std::string format_tick(double value, int decimals) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, decimals);
  std::string text(buf, r.ptr);
  // "-0", "-0.0": a value that rounds to zero is printed without its sign.
  if (text.front() == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
  return text;
}

}  // namespace loopscope
