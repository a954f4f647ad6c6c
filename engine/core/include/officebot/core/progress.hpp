#pragma once
/// \file Progress of a long loop as plain lines, for logs (a Slurm or CI log, a pipe): a line at
/// most every `interval` seconds while the work goes on, and one when it is all done, with the
/// count, the rates and the time left, e.g.
///   progress: 36/60 trials (60 %), 0.4 trials/s, 1.2e+06 steps/s, ETA 1:03
/// No carriage returns or escapes. Used by `officebot run` when stderr is not a terminal, and by
/// `officebot frames` and `officebot episode` (docs/experiments.md, "Running").
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

namespace officebot {

class ProgressLines {
 public:
  /// `total` units of work, called `unit` in the lines ("trials", "frames", "steps"), a line at
  /// most every `interval` seconds (0: at every update that moved), written to `out`.
  ProgressLines(std::size_t total, std::string unit, double interval = 10.0, std::FILE* out = stderr);
  /// `done` of the total are done now, `ran` of them by this process since it started (the rest
  /// were kept from before: they do not count towards the rate), `steps` simulated steps so far
  /// (negative: no steps/s in the line, as when the unit is steps). Writes a line when `done` moved since the last one and
  /// `interval` has passed, or when all are done, or when `force`d (the work ends early: an
  /// episode finished before its step cap). Returns whether it wrote.
  bool update(std::size_t done, std::size_t ran, double steps = -1, bool force = false);
  /// The line update() writes for these counts after `seconds` (for tests).
  [[nodiscard]] std::string line(std::size_t done, std::size_t ran, double steps, double seconds) const;

 private:
  std::size_t total_;
  std::string unit_;
  double interval_;
  std::FILE* out_;
  std::size_t last_done_ = 0;
  bool wrote_final_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace officebot
