#pragma once
/// \file Progress of a long loop as plain lines, for logs (a Slurm or CI log, a pipe): one line
/// each time another tenth of the work is done, with the time so far and an estimate of the time
/// left, e.g. "progress: 36 of 60 trials (60 %), 95 s, about 63 s left". No carriage returns or
/// escapes. Used by `officebot run` when stderr is not a terminal and by `officebot frames`.
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

namespace officebot {

class ProgressLines {
 public:
  /// `total` units of work, called `unit` in the lines ("trials", "frames"), written to `out`.
  ProgressLines(std::size_t total, std::string unit, std::FILE* out = stderr);
  /// `done` of the total are done now, `ran` of them by this process since it started (the rest
  /// were kept from before: they do not count towards the rate). Writes a line when `done`
  /// reaches another tenth of the total; units done together share a line. Returns whether it wrote.
  bool update(std::size_t done, std::size_t ran);

 private:
  std::size_t total_;
  std::string unit_;
  std::FILE* out_;
  std::size_t tenths_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace officebot
