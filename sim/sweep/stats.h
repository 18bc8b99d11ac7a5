#pragma once
// Means and 95% confidence intervals over trials (docs/sweep.md "Confidence intervals").
// The interval is mean +- t_{0.975, n-1} * s / sqrt(n) with the sample standard deviation s
// (Student t). With n < 2 it is undefined: lo and hi are NaN, and CSV files leave them empty.

#include <span>

namespace loopscope {

struct MeanCi {
  int n = 0;
  double mean = 0.0;  // NaN when n == 0
  double lo = 0.0;    // NaN when n < 2
  double hi = 0.0;    // NaN when n < 2
};

// Sums in the order given, so the result depends only on the values and their order.
MeanCi mean_ci95(std::span<const double> values);

// The p-quantile of Student's t distribution with `df` degrees of freedom, for 0.5 <= p < 1.
// REQUIRES: df >= 1.
double student_t_quantile(double p, int df);

// P(T <= t) for Student's t with `df` degrees of freedom (Abramowitz and Stegun 26.7.3/4).
double student_t_cdf(double t, int df);

}  // namespace loopscope
