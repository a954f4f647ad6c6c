#include "officebot/core/error.hpp"

namespace officebot {

std::string SourceMark::str() const {
  if (line <= 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

LoadError::LoadError(SourceMark mark, const std::string& message)
    : std::runtime_error(mark.str() + ": " + message), mark_(std::move(mark)), message_(message) {}

}  // namespace officebot
