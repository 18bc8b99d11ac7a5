#include "sim/sweep/stats.h"

#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

namespace loopscope {

double student_t_cdf(double t, int df) {
  assert(df >= 1);
  // A&S 26.7.3 (odd df) and 26.7.4 (even df): finite sums in cos^2(theta), exact up to
  // rounding, and needing only trigonometric functions (no lgamma, whose glibc version
  // writes a global and is not thread-safe).
  const double theta = std::atan(t / std::sqrt(static_cast<double>(df)));
  const double s = std::sin(theta), c2 = std::cos(theta) * std::cos(theta);
  double a;  // A(t | df) = P(|T| <= t)
  if (df % 2 == 1) {
    double sum = 0.0, term = 1.0;
    if (df > 1) {
      sum = 1.0;
      for (int k = 3; k <= df - 2; k += 2) {
        term *= c2 * static_cast<double>(k - 1) / static_cast<double>(k);
        sum += term;
      }
      sum *= s * std::cos(theta);
    }
    a = 2.0 / std::numbers::pi * (theta + sum);
  } else {
    double sum = 1.0, term = 1.0;
    for (int k = 2; k <= df - 2; k += 2) {
      term *= c2 * static_cast<double>(k - 1) / static_cast<double>(k);
      sum += term;
    }
    a = s * sum;
  }
  return 0.5 + 0.5 * a;
}

namespace {
// Hill (1970, CACM Algorithm 396)'s Cornish-Fisher expansion around the normal quantile:
// below 1e-10 relative error for the df where it is used, and O(1) instead of O(df).
double cornish_fisher_t(double z, double df) {
  const double z2 = z * z;
  const double g1 = (z2 + 1.0) * z / 4.0;
  const double g2 = ((5.0 * z2 + 16.0) * z2 + 3.0) * z / 96.0;
  const double g3 = (((3.0 * z2 + 19.0) * z2 + 17.0) * z2 - 15.0) * z / 384.0;
  const double g4 =
      ((((79.0 * z2 + 776.0) * z2 + 1482.0) * z2 - 1920.0) * z2 - 945.0) * z / 92160.0;
  return z + g1 / df + g2 / (df * df) + g3 / (df * df * df) + g4 / (df * df * df * df);
}

// The standard normal quantile by bisection on erfc (only needed for large df).
double normal_quantile(double p) {
  double lo = 0.0, hi = 40.0;
  for (int i = 0; i < 200 && lo < hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    (1.0 - 0.5 * std::erfc(mid / std::numbers::sqrt2) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

constexpr int kExactMaxDf = 200;
}  // namespace

double student_t_quantile(double p, int df) {
  assert(df >= 1 && p >= 0.5 && p < 1.0);
  if (df > kExactMaxDf) return cornish_fisher_t(normal_quantile(p), static_cast<double>(df));
  double lo = 0.0, hi = 1.0;
  while (student_t_cdf(hi, df) < p) hi *= 2.0;
  // Bisection to adjacent doubles: deterministic, and the CDF is monotone.
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    (student_t_cdf(mid, df) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

MeanCi mean_ci95(std::span<const double> values) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  MeanCi r;
  r.n = static_cast<int>(values.size());
  if (r.n == 0) {
    r.mean = r.lo = r.hi = kNaN;
    return r;
  }
  double sum = 0.0;
  for (double v : values) sum += v;
  r.mean = sum / r.n;
  if (r.n < 2) {
    r.lo = r.hi = kNaN;
    return r;
  }
  // Two passes: the squared deviations from the mean, not sum(x^2) - n*mean^2, which
  // cancels badly when the spread is small against the mean.
  double ss = 0.0;
  for (double v : values) ss += (v - r.mean) * (v - r.mean);
  const double sd = std::sqrt(ss / (r.n - 1));
  const double half = student_t_quantile(0.975, r.n - 1) * sd / std::sqrt(static_cast<double>(r.n));
  r.lo = r.mean - half;
  r.hi = r.mean + half;
  return r;
}

}  // namespace loopscope
