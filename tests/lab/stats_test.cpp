// engine/lab statistics against numbers worked by hand (and printed t tables), the hashes against
// FIPS 180-4's examples.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "officebot/lab/files.hpp"
#include "officebot/lab/report.hpp"
#include "officebot/lab/stats.hpp"
#include "officebot/lab/tables.hpp"

namespace officebot::lab {
namespace {

// Two-sided 95 % and 99 % critical values of Student's t, as printed in every statistics textbook.
TEST(Stats, StudentTQuantilesMatchThePrintedTable) {
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.7062, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.975, 2), 4.3027, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.975, 7), 2.3646, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.975, 9), 2.2622, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.975, 29), 2.0452, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.995, 10), 3.1693, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.95, 5), 2.0150, 1e-4);
  // Large df: the normal quantile.
  EXPECT_NEAR(student_t_quantile(0.975, 1e7), 1.95996, 1e-5);
  EXPECT_NEAR(student_t_quantile(0.025, 9), -2.2622, 1e-4);
  EXPECT_DOUBLE_EQ(student_t_quantile(0.5, 4), 0.0);
}

TEST(Stats, StudentTCdfIsTheInverseOfTheQuantile) {
  EXPECT_NEAR(student_t_cdf(0, 3), 0.5, 1e-15);
  EXPECT_NEAR(student_t_cdf(2.2622, 9), 0.975, 1e-5);
  EXPECT_NEAR(student_t_cdf(-2.2622, 9), 0.025, 1e-5);
  // df = 1 is the Cauchy distribution: P(T <= 1) = 3/4.
  EXPECT_NEAR(student_t_cdf(1, 1), 0.75, 1e-12);
  for (double df : {1.5, 3.72, 12.0, 100.0}) {
    for (double p : {0.6, 0.9, 0.975, 0.999}) EXPECT_NEAR(student_t_cdf(student_t_quantile(p, df), df), p, 1e-10);
  }
}

// The textbook example {2, 4, 4, 4, 5, 5, 7, 9}: n = 8, mean 5, sum of squares 9+1+1+1+0+0+4+16 =
// 32, s^2 = 32/7, s = 2.138090; t(0.975, 7) = 2.364624; half width = 2.364624 * 2.138090 / sqrt(8)
// = 1.787487, so the 95 % CI is [3.212513, 6.787487].
TEST(Stats, ConfidenceIntervalOfTheTextbookExample) {
  const std::vector<double> x{2, 4, 4, 4, 5, 5, 7, 9};
  const Summary s = summarize(x);
  EXPECT_EQ(s.n, 8u);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.sd, 2.138090, 1e-6);
  EXPECT_DOUBLE_EQ(s.min, 2.0);
  EXPECT_DOUBLE_EQ(s.max, 9.0);
  EXPECT_NEAR(s.ci_low, 3.212513, 1e-6);
  EXPECT_NEAR(s.ci_high, 6.787487, 1e-6);
}

// Quantiles by linear interpolation (type 7): {2, 4, 4, 4, 5, 5, 7, 9} sorted; median: h = 7 x 0.5 =
// 3.5 -> 4 + 0.5 (5 - 4) = 4.5; 90th: h = 6.3 -> 7 + 0.3 (9 - 7) = 7.6. {1, 2, 3, 4}: h = 2.7 -> 3.7.
TEST(Stats, MedianAndNinetiethPercentileInterpolateBetweenOrderStatistics) {
  const std::vector<double> x{9, 2, 4, 5, 4, 7, 4, 5};  // unsorted on purpose
  const Summary s = summarize(x);
  EXPECT_DOUBLE_EQ(s.median, 4.5);
  EXPECT_DOUBLE_EQ(s.p90, 7.6);
  EXPECT_DOUBLE_EQ(quantile(std::vector<double>{1, 2, 3, 4}, 0.9), 3.7);
  EXPECT_DOUBLE_EQ(quantile(std::vector<double>{1, 2, 3, 4}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(std::vector<double>{1, 2, 3, 4}, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(summarize(std::vector<double>{3}).p90, 3.0);
  EXPECT_TRUE(std::isnan(summarize(std::vector<double>{}).median));
}

TEST(Stats, TooFewValuesGiveNoInterval) {
  const Summary one = summarize(std::vector<double>{3});
  EXPECT_DOUBLE_EQ(one.mean, 3.0);
  EXPECT_TRUE(std::isnan(one.sd));
  EXPECT_TRUE(std::isnan(one.ci_low));
  EXPECT_TRUE(std::isnan(summarize(std::vector<double>{}).mean));
  // All equal: a zero-width interval, not NaN.
  const Summary flat = summarize(std::vector<double>{4, 4, 4});
  EXPECT_DOUBLE_EQ(flat.ci_low, 4.0);
  EXPECT_DOUBLE_EQ(flat.ci_high, 4.0);
}

// Paired by hand: baseline {10, 12, 14}, treatment {8, 9, 13}.
//   differences {2, 3, 1}: mean 2, sd 1, se 1/sqrt(3) = 0.577350; t(0.975, 2) = 4.302653:
//   CI 2 -/+ 2.484138 = [-0.484138, 4.484138].
//   R = 10/12 = 0.833333, reduction 1 - R = 0.166667; residuals t_i - R b_i = {-1/3, -1, 4/3},
//   mean 0, variance (1/9 + 1 + 16/9) / 2 = 13/9 = 1.444444, sd 1.201850; se(R) = 1.201850 /
//   sqrt(3) / 12 = 0.057824; half width 4.302653 * 0.057824 = 0.248797: [-0.082130, 0.415464].
TEST(Stats, PairedReductionWorkedByHand) {
  const std::vector<double> b{10, 12, 14}, t{8, 9, 13};
  const Reduction r = reduction(b, t, true);
  EXPECT_DOUBLE_EQ(r.df, 2.0);
  EXPECT_DOUBLE_EQ(r.difference, 2.0);
  EXPECT_NEAR(r.difference_low, -0.484138, 1e-6);
  EXPECT_NEAR(r.difference_high, 4.484138, 1e-6);
  EXPECT_NEAR(r.relative, 1.0 / 6.0, 1e-12);
  EXPECT_NEAR(r.relative_low, -0.082130, 1e-6);
  EXPECT_NEAR(r.relative_high, 0.415464, 1e-6);
  EXPECT_THROW((void)reduction(b, std::vector<double>{1, 2}, true), std::invalid_argument);
}

// Unpaired (Welch) by hand, same numbers: variances 4 and 7, vb = 4/3, vt = 7/3, se =
// sqrt(11/3) = 1.914854; df = (11/3)^2 / ((4/3)^2 / 2 + (7/3)^2 / 2) = 121/9 / (65/18) = 3.723077.
// se(R) = R sqrt(vt / 10^2 + vb / 12^2) = 0.833333 * sqrt(0.023333 + 0.009259) = 0.150445.
TEST(Stats, UnpairedReductionUsesWelch) {
  const std::vector<double> b{10, 12, 14}, t{8, 9, 13};
  const Reduction r = reduction(b, t, false);
  EXPECT_NEAR(r.df, 3.723077, 1e-6);
  const double q = student_t_quantile(0.975, r.df);
  EXPECT_GT(q, 2.7764);  // between t(0.975, 4) = 2.7764 ...
  EXPECT_LT(q, 3.1824);  // ... and t(0.975, 3) = 3.1824
  EXPECT_NEAR(r.difference_high - r.difference, q * 1.914854, 1e-5);
  EXPECT_NEAR(r.relative_high - r.relative, q * 0.150445, 1e-5);
}

TEST(Stats, HistogramBinsAreHalfOpenButTheLast) {
  const std::vector<double> x{0, 1, 2, 3, 4};
  const Histogram h = histogram(x, 2, 0.0, 4.0);
  EXPECT_EQ(h.counts, (std::vector<std::size_t>{2, 3}));
  EXPECT_DOUBLE_EQ(h.width(), 2.0);
  const Histogram a = histogram(x, 4);  // range from the data
  EXPECT_EQ(a.counts, (std::vector<std::size_t>{1, 1, 1, 2}));
  EXPECT_EQ(histogram(std::vector<double>{5, 5}, 3).counts, (std::vector<std::size_t>{0, 2, 0}));
}

TEST(Files, Sha256OfTheStandardExamples) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Files, Base64OfRfc4648Examples) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
}

TEST(Files, SafeNamesNeverLeaveTheirFolder) {
  EXPECT_TRUE(is_safe_name("no-adjustment"));
  EXPECT_TRUE(is_safe_name("adj@jitter=0.1,slack=500"));
  EXPECT_FALSE(is_safe_name(".."));
  EXPECT_FALSE(is_safe_name(".hidden"));
  EXPECT_FALSE(is_safe_name("a/b"));
  EXPECT_FALSE(is_safe_name(""));
  EXPECT_FALSE(is_safe_name("a b"));
  EXPECT_TRUE(is_safe_relative_path("frames/f_0001.png"));
  EXPECT_FALSE(is_safe_relative_path("../x"));
  EXPECT_FALSE(is_safe_relative_path("a//b"));
  EXPECT_FALSE(is_safe_relative_path("/etc/passwd"));
}

TEST(Tables, NumbersAreFormattedWithFixedDecimals) {
  EXPECT_EQ(format_number(3956.0), "3956.0");
  EXPECT_EQ(format_number(-17.4924), "-17.5");
  EXPECT_EQ(format_number(-0.01), "0.0");
  EXPECT_EQ(format_number(NAN), "n/a");
  EXPECT_EQ(format_number(nlohmann::json(nullptr)), "n/a");
  EXPECT_EQ(format_number(2.5, 0), "2");  // round half to even, as printf does
}

}  // namespace
}  // namespace officebot::lab
