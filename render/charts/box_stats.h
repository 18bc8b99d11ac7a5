#pragma once
// The five numbers of a boxplot, computed the way matplotlib's boxplot does
// (matplotlib.cbook.boxplot_stats with whis = 1.5), so our figures and a matplotlib
// figure of the same data agree:
// - quantiles by numpy's default "linear" method: on the sorted sample x[0..n-1],
//   h = (n - 1) p, q = x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h]);
// - whiskers reach the most extreme data point within 1.5 IQR of the box
//   (low >= Q1 - 1.5 IQR, high <= Q3 + 1.5 IQR), and never into the box;
// - outliers are the points beyond the whiskers.

#include <span>
#include <vector>

namespace loopscope {

struct BoxStats {
  int n = 0;  // 0: no data; every other field is then NaN and `outliers` empty
  double q1 = 0.0;
  double median = 0.0;
  double q3 = 0.0;
  double whisker_low = 0.0;
  double whisker_high = 0.0;
  double mean = 0.0;
  double min = 0.0;
  double max = 0.0;
  std::vector<double> outliers;  // ascending

  double iqr() const { return q3 - q1; }
};

// The p-quantile (0 <= p <= 1) of an ascending sample by numpy's "linear" method.
// REQUIRES: `sorted` non-empty and ascending.
double linear_quantile(std::span<const double> sorted, double p);

// REQUIRES: every value finite. `whisker_iqr` is matplotlib's `whis` (1.5 by default).
BoxStats compute_box_stats(std::span<const double> values, double whisker_iqr = 1.5);

}  // namespace loopscope
