#pragma once
/// \file Statistics of trial metrics: mean, sample standard deviation, Student-t confidence
/// intervals, the relative reduction between two variants with its interval, histograms.
///
/// Pure functions of their inputs; the methods are documented in docs/experiments.md §6.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace officebot::lab {

/// P(T <= t) for Student's t with `df` degrees of freedom (df > 0, need not be an integer).
[[nodiscard]] double student_t_cdf(double t, double df);
/// The p-quantile of Student's t (0 < p < 1), e.g. student_t_quantile(0.975, 9) = 2.2622.
[[nodiscard]] double student_t_quantile(double p, double df);

/// The p-quantile (0 <= p <= 1) by linear interpolation between order statistics (Hyndman & Fan
/// type 7, R's and NumPy's default): x sorted, h = (n - 1) p, x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h]).
/// quantile({1, 2, 3, 4}, 0.9) = 3.7. NaN for no values.
[[nodiscard]] double quantile(std::span<const double> x, double p);

/// n, mean, sample sd (n - 1), min, median, 90th percentile (quantile()), max and the two-sided CI
/// of the mean by Student's t. With n < 2 the sd and the interval are NaN; with n = 0 everything
/// but n is NaN.
struct Summary {
  std::size_t n = 0;
  double mean = 0;
  double sd = 0;
  double min = 0;
  double median = 0;
  double p90 = 0;
  double max = 0;
  /// mean -/+ t_{(1+c)/2, n-1} sd / sqrt(n)
  double ci_low = 0;
  double ci_high = 0;
  double confidence = 0.95;
};
[[nodiscard]] Summary summarize(std::span<const double> x, double confidence = 0.95);

/// How much smaller `treatment` is than `baseline`.
/// - difference = mean(baseline) - mean(treatment), with its CI (paired: t on the differences,
///   df = n - 1; unpaired: Welch's t with the Welch-Satterthwaite df);
/// - relative = 1 - mean(treatment) / mean(baseline) (0.175 = 17.5 % fewer), with its CI by the
///   delta method for the ratio of means R = mean(t) / mean(b): paired, se(R) = sd(t_i - R b_i) /
///   (sqrt(n) mean(b)); unpaired, se(R) = R sqrt(s_t^2 / (n_t mean(t)^2) + s_b^2 / (n_b mean(b)^2));
///   the same t quantile and df as the difference.
/// Paired needs equal lengths (trial i of each variant shares its seed).
struct Reduction {
  bool paired = true;
  std::size_t n_baseline = 0;
  std::size_t n_treatment = 0;
  double df = 0;
  double baseline_mean = 0;
  double treatment_mean = 0;
  double difference = 0;
  double difference_low = 0;
  double difference_high = 0;
  double relative = 0;
  double relative_low = 0;
  double relative_high = 0;
  double confidence = 0.95;
};
/// Throws std::invalid_argument when paired and the lengths differ.
[[nodiscard]] Reduction reduction(std::span<const double> baseline, std::span<const double> treatment, bool paired,
                                  double confidence = 0.95);

/// Equal-width bins over [lo, hi]; the last bin is closed (a value equal to hi counts in it).
struct Histogram {
  double lo = 0;
  double hi = 1;
  std::vector<std::size_t> counts;
  [[nodiscard]] double width() const { return counts.empty() ? 0 : (hi - lo) / static_cast<double>(counts.size()); }
};
/// `bins` >= 1. Without a range, [min, max] of the data (widened by 0.5 each side when they are
/// equal). Values outside a given range are not counted.
[[nodiscard]] Histogram histogram(std::span<const double> x, int bins, std::optional<double> lo = std::nullopt,
                                  std::optional<double> hi = std::nullopt);

}  // namespace officebot::lab
