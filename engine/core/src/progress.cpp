#include "officebot/core/progress.hpp"

#include <utility>

namespace officebot {

ProgressLines::ProgressLines(std::size_t total, std::string unit, std::FILE* out)
    : total_(total), unit_(std::move(unit)), out_(out), start_(std::chrono::steady_clock::now()) {}

bool ProgressLines::update(std::size_t done, std::size_t ran) {
  if (total_ == 0) return false;
  bool due = false;
  while (tenths_ < 10 && done * 10 >= total_ * (tenths_ + 1)) {
    ++tenths_;
    due = true;
  }
  if (!due || ran == 0) return false;
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double left = done >= total_ ? 0.0 : t / static_cast<double>(ran) * static_cast<double>(total_ - done);
  std::fprintf(out_, "progress: %zu of %zu %s (%zu %%), %.0f s, about %.0f s left\n", done, total_, unit_.c_str(),
               done * 100 / total_, t, left);
  std::fflush(out_);
  return true;
}

}  // namespace officebot
