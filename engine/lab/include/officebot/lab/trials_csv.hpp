#pragma once
/// \file trials.csv: results.json's trials as one flat table, a row per trial, for a spreadsheet
/// or pandas (docs/formats.md, "trials.csv"). Written beside results.json by every run, merge and
/// `officebot report`, from results.json alone.
#include <string>

#include <nlohmann/json.hpp>

namespace officebot::lab {

/// The table of `trials` (results.json's "trials" array), in their order. Columns: experiment,
/// variant, run, index, seed, then every key of "params" and of "metrics" that any trial has, as
/// `params.KEY` and `metrics.KEY` in the order first met (a trial's keys sorted, as in
/// results.json). Nested objects are flattened with dots (`params.faults.people`); arrays are
/// their compact JSON text. Numbers are written as results.json writes them (integers exactly,
/// reals to round-trip), booleans as true/false, a missing value or null as an empty field.
/// RFC 4180 quoting (a field with a comma, quote or line break is quoted, its quotes doubled);
/// lines end with "\n". Throws std::invalid_argument if `trials` is not an array of objects.
[[nodiscard]] std::string trials_csv(const nlohmann::json& trials);

}  // namespace officebot::lab
