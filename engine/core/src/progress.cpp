#include "officebot/core/progress.hpp"

#include <utility>

namespace officebot {

ProgressLines::ProgressLines(std::size_t total, std::string unit, double interval, std::FILE* out)
    : total_(total), unit_(std::move(unit)), interval_(interval), out_(out), start_(std::chrono::steady_clock::now()),
      last_(start_) {}

std::string ProgressLines::line(std::size_t done, std::size_t ran, double steps, double seconds) const {
  char buf[256];
  const double rate = seconds > 0 ? static_cast<double>(ran) / seconds : 0.0;
  std::string eta = "--:--";
  if (done >= total_) {
    eta = "0:00";
  } else if (ran > 0 && seconds > 0) {
    const long s = static_cast<long>(seconds / static_cast<double>(ran) * static_cast<double>(total_ - done));
    std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
    eta = buf;
  }
  const std::size_t percent = total_ == 0 ? 100 : done * 100 / total_;
  std::string out;
  std::snprintf(buf, sizeof buf, "progress: %zu/%zu %s (%zu %%), %.3g %s/s", done, total_, unit_.c_str(), percent, rate,
                unit_.c_str());
  out = buf;
  if (steps >= 0) {
    std::snprintf(buf, sizeof buf, ", %.3g steps/s", seconds > 0 ? steps / seconds : 0.0);
    out += buf;
  }
  return out + ", ETA " + eta;
}

bool ProgressLines::update(std::size_t done, std::size_t ran, double steps, bool force) {
  if (wrote_final_ || done == last_done_) return false;
  const auto now = std::chrono::steady_clock::now();
  const bool final = done >= total_ || force;
  if (!final && std::chrono::duration<double>(now - last_).count() < interval_) return false;
  const double seconds = std::chrono::duration<double>(now - start_).count();
  std::fprintf(out_, "%s\n", line(done, ran, steps, seconds).c_str());
  std::fflush(out_);
  last_ = now;
  last_done_ = done;
  wrote_final_ = final;
  return true;
}

}  // namespace officebot
