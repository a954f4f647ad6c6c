#pragma once
/// \file Reading YAML with errors that say file, line and what was expected.
///
/// Every loader reads through a YamlDoc: a value of the wrong type, a missing key, an unknown
/// key or a non-finite number throws LoadError at that node's line and column.
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "officebot/core/error.hpp"

namespace officebot {

class YamlDoc {
 public:
  /// Reads and parses a file; a missing or unreadable file or a syntax error throws LoadError.
  static YamlDoc load(const std::filesystem::path& path);
  /// Parses text held in memory; `name` stands for the file in messages, `folder` for its folder
  /// (where relative paths inside it resolve; empty: the working directory).
  static YamlDoc parse(const std::string& text, std::string name, std::filesystem::path folder = {});

  [[nodiscard]] const YAML::Node& root() const { return root_; }
  [[nodiscard]] const std::string& file() const { return file_; }
  /// The file's folder, against which relative paths inside it are resolved.
  [[nodiscard]] const std::filesystem::path& folder() const { return folder_; }

  [[nodiscard]] SourceMark mark(const YAML::Node& node) const;
  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const;

  /// The node must be a map holding only these keys.
  void expect_map(const YAML::Node& node, std::initializer_list<std::string_view> allowed) const;
  void expect_sequence(const YAML::Node& node, std::string_view what) const;
  /// The value at `key`, which must exist.
  [[nodiscard]] YAML::Node child(const YAML::Node& map, std::string_view key) const;

  [[nodiscard]] double number(const YAML::Node& map, std::string_view key) const;
  /// A number in [lo, hi].
  [[nodiscard]] double number_in(const YAML::Node& map, std::string_view key, double lo, double hi) const;
  [[nodiscard]] double number_in_or(const YAML::Node& map, std::string_view key, double lo, double hi,
                                    double fallback) const;
  [[nodiscard]] long integer(const YAML::Node& map, std::string_view key) const;
  [[nodiscard]] long integer_or(const YAML::Node& map, std::string_view key, long fallback) const;
  [[nodiscard]] std::string string(const YAML::Node& map, std::string_view key) const;
  [[nodiscard]] std::string string_or(const YAML::Node& map, std::string_view key, std::string fallback) const;
  [[nodiscard]] bool boolean(const YAML::Node& map, std::string_view key) const;
  [[nodiscard]] bool boolean_or(const YAML::Node& map, std::string_view key, bool fallback) const;
  /// A sequence of exactly `n` finite numbers (n = 0: any length).
  [[nodiscard]] std::vector<double> numbers(const YAML::Node& node, std::size_t n, std::string_view what) const;
  [[nodiscard]] std::vector<double> numbers(const YAML::Node& map, std::string_view key, std::size_t n) const;
  /// A scalar node read as a finite number.
  [[nodiscard]] double as_number(const YAML::Node& node, std::string_view what) const;
  [[nodiscard]] std::string as_string(const YAML::Node& node, std::string_view what) const;

  /// The document must declare `format: <expected>/<major>` with a major version we read.
  void expect_format(std::string_view expected, int major) const;

 private:
  YamlDoc(YAML::Node root, std::string file, std::filesystem::path folder)
      : root_(std::move(root)), file_(std::move(file)), folder_(std::move(folder)) {}
  YAML::Node root_;
  std::string file_;
  std::filesystem::path folder_;
};

}  // namespace officebot
