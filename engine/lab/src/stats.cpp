#include "officebot/lab/stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace officebot::lab {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Continued fraction of the regularised incomplete beta function (modified Lentz's method).
double beta_fraction(double a, double b, double x) {
  constexpr double tiny = 1e-300;
  const double qab = a + b, qap = a + 1, qam = a - 1;
  double c = 1, d = 1 - qab * x / qap;
  if (std::fabs(d) < tiny) d = tiny;
  d = 1 / d;
  double h = d;
  for (int m = 1; m <= 500; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1 + aa * d;
    if (std::fabs(d) < tiny) d = tiny;
    c = 1 + aa / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1 + aa * d;
    if (std::fabs(d) < tiny) d = tiny;
    c = 1 + aa / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1 / d;
    const double del = d * c;
    h *= del;
    if (std::fabs(del - 1) < 1e-16) break;
  }
  return h;
}

// I_x(a, b), the regularised incomplete beta function.
double incomplete_beta(double a, double b, double x) {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  const double front =
      std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1) / (a + b + 2)) return front * beta_fraction(a, b, x) / a;
  return 1 - front * beta_fraction(b, a, 1 - x) / b;
}

double mean_of(std::span<const double> x) {
  double s = 0;
  for (double v : x) s += v;
  return s / static_cast<double>(x.size());
}

double variance_of(std::span<const double> x, double mean) {
  double s = 0;
  for (double v : x) s += (v - mean) * (v - mean);
  return s / static_cast<double>(x.size() - 1);
}

}  // namespace

double student_t_cdf(double t, double df) {
  if (!(df > 0)) throw std::invalid_argument("student_t_cdf: df must be > 0");
  if (std::isinf(t)) return t > 0 ? 1 : 0;
  // P(|T| > |t|) = I_{df / (df + t^2)}(df / 2, 1 / 2).
  const double tail = 0.5 * incomplete_beta(df / 2, 0.5, df / (df + t * t));
  return t >= 0 ? 1 - tail : tail;
}

double student_t_quantile(double p, double df) {
  if (!(p > 0 && p < 1)) throw std::invalid_argument("student_t_quantile: p must be in (0, 1)");
  if (!(df > 0)) throw std::invalid_argument("student_t_quantile: df must be > 0");
  if (p < 0.5) return -student_t_quantile(1 - p, df);
  if (p == 0.5) return 0;
  // Bracket, then bisect: the cdf is monotonic; 200 halvings reach the double's resolution.
  double lo = 0, hi = 1;
  while (student_t_cdf(hi, df) < p) {
    lo = hi;
    hi *= 2;
    if (hi > 1e300) return std::numeric_limits<double>::infinity();
  }
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (student_t_cdf(mid, df) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double quantile(std::span<const double> x, double p) {
  if (x.empty()) return kNaN;
  std::vector<double> sorted(x.begin(), x.end());
  std::sort(sorted.begin(), sorted.end());
  const double h = (static_cast<double>(sorted.size()) - 1) * std::clamp(p, 0.0, 1.0);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

Summary summarize(std::span<const double> x, double confidence) {
  Summary s;
  s.n = x.size();
  s.confidence = confidence;
  if (x.empty()) {
    s.mean = s.sd = s.min = s.median = s.p90 = s.max = s.ci_low = s.ci_high = kNaN;
    return s;
  }
  s.mean = mean_of(x);
  s.min = *std::min_element(x.begin(), x.end());
  s.max = *std::max_element(x.begin(), x.end());
  s.median = quantile(x, 0.5);
  s.p90 = quantile(x, 0.9);
  if (x.size() < 2) {
    s.sd = s.ci_low = s.ci_high = kNaN;
    return s;
  }
  s.sd = std::sqrt(variance_of(x, s.mean));
  const double n = static_cast<double>(x.size());
  const double half = student_t_quantile(0.5 + confidence / 2, n - 1) * s.sd / std::sqrt(n);
  s.ci_low = s.mean - half;
  s.ci_high = s.mean + half;
  return s;
}

Reduction reduction(std::span<const double> baseline, std::span<const double> treatment, bool paired,
                    double confidence) {
  if (paired && baseline.size() != treatment.size()) {
    throw std::invalid_argument("reduction: paired samples must have the same length");
  }
  Reduction r;
  r.paired = paired;
  r.confidence = confidence;
  r.n_baseline = baseline.size();
  r.n_treatment = treatment.size();
  r.baseline_mean = baseline.empty() ? kNaN : mean_of(baseline);
  r.treatment_mean = treatment.empty() ? kNaN : mean_of(treatment);
  r.difference = r.baseline_mean - r.treatment_mean;
  const double ratio = r.treatment_mean / r.baseline_mean;
  r.relative = 1 - ratio;
  r.difference_low = r.difference_high = r.relative_low = r.relative_high = r.df = kNaN;
  if (baseline.size() < 2 || treatment.size() < 2) return r;

  double se_difference = 0, se_ratio = 0;
  if (paired) {
    const double n = static_cast<double>(baseline.size());
    std::vector<double> d(baseline.size()), e(baseline.size());
    for (std::size_t i = 0; i < baseline.size(); ++i) {
      d[i] = baseline[i] - treatment[i];
      // Linearised residual of the ratio estimator: t_i - R b_i.
      e[i] = treatment[i] - ratio * baseline[i];
    }
    se_difference = std::sqrt(variance_of(d, mean_of(d)) / n);
    se_ratio = std::sqrt(variance_of(e, mean_of(e)) / n) / std::fabs(r.baseline_mean);
    r.df = n - 1;
  } else {
    const double nb = static_cast<double>(baseline.size()), nt = static_cast<double>(treatment.size());
    const double vb = variance_of(baseline, r.baseline_mean) / nb;
    const double vt = variance_of(treatment, r.treatment_mean) / nt;
    se_difference = std::sqrt(vb + vt);
    // Welch-Satterthwaite degrees of freedom (n - 1 of the two when both variances vanish).
    r.df = (vb + vt) > 0 ? (vb + vt) * (vb + vt) / (vb * vb / (nb - 1) + vt * vt / (nt - 1)) : nb + nt - 2;
    se_ratio = std::fabs(ratio) * std::sqrt(vt / (r.treatment_mean * r.treatment_mean) +
                                            vb / (r.baseline_mean * r.baseline_mean));
  }
  const double t = student_t_quantile(0.5 + confidence / 2, r.df);
  r.difference_low = r.difference - t * se_difference;
  r.difference_high = r.difference + t * se_difference;
  r.relative_low = r.relative - t * se_ratio;
  r.relative_high = r.relative + t * se_ratio;
  return r;
}

Histogram histogram(std::span<const double> x, int bins, std::optional<double> lo, std::optional<double> hi) {
  if (bins < 1) throw std::invalid_argument("histogram: bins must be >= 1");
  Histogram h;
  h.counts.assign(static_cast<std::size_t>(bins), 0);
  if (lo && hi) {
    h.lo = *lo;
    h.hi = *hi;
  } else if (!x.empty()) {
    h.lo = lo ? *lo : *std::min_element(x.begin(), x.end());
    h.hi = hi ? *hi : *std::max_element(x.begin(), x.end());
  }
  if (!(h.hi > h.lo)) {
    h.lo -= 0.5;
    h.hi += 0.5;
  }
  for (double v : x) {
    if (v < h.lo || v > h.hi) continue;
    auto bin = static_cast<std::size_t>((v - h.lo) / (h.hi - h.lo) * bins);
    h.counts[std::min(bin, h.counts.size() - 1)] += 1;
  }
  return h;
}

}  // namespace officebot::lab
