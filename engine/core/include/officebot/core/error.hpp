#pragma once
/// \file Load-time errors: one type, carrying where (file:line:column) and what was expected.
#include <filesystem>
#include <stdexcept>
#include <string>

namespace officebot {

/// A place in a source file; line and column count from 1 (0 = unknown).
struct SourceMark {
  std::string file;
  int line = 0;
  int column = 0;
  /// "file:line:column", or "file" when the line is unknown.
  [[nodiscard]] std::string str() const;
};

/// Thrown by every loader (office, robot, modules, library, experiments) when its input is bad.
/// what() reads "file:line:column: message", the form compilers use, so editors can jump to it.
class LoadError : public std::runtime_error {
 public:
  LoadError(SourceMark mark, const std::string& message);
  [[nodiscard]] const SourceMark& mark() const noexcept { return mark_; }
  /// The message without the place.
  [[nodiscard]] const std::string& message() const noexcept { return message_; }

 private:
  SourceMark mark_;
  std::string message_;
};

}  // namespace officebot
