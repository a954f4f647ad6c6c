#pragma once
/// \file The report's tables, computed from the trials (results.json "tables"), and the one
/// number format the report uses, so that a reader (or a test) finds results.json's numbers in it.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "officebot/lab/spec.hpp"

namespace officebot::lab {

/// The tables of every experiment of the plan, in order. `trials` are result.json objects in plan
/// order. NaN (too few trials for a CI) is stored as null. The forms are in docs/experiments.md §7.
[[nodiscard]] nlohmann::json compute_tables(const Plan& plan, const std::vector<nlohmann::json>& trials);

/// Fixed-point with `decimals` digits ("3956.0", "-17.5"); null or NaN -> "n/a". The report prints
/// metric values with 1 decimal, percentages with 1 decimal, counts as integers.
[[nodiscard]] std::string format_number(const nlohmann::json& value, int decimals = 1);
[[nodiscard]] std::string format_number(double value, int decimals = 1);

/// The metric of each trial of `variant` (bools as 0/1; trials without it are left out), in index
/// order, with their indices.
struct MetricValues {
  std::vector<int> index;
  std::vector<double> value;
};
[[nodiscard]] MetricValues metric_values(const std::vector<const nlohmann::json*>& trials, const std::string& variant,
                                         const std::string& metric);

}  // namespace officebot::lab
