#pragma once
// Where tests find the repository's assets and write scratch files.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace officebot::test {

inline std::filesystem::path source_dir() { return OFFICEBOT_SOURCE_DIR; }
inline std::filesystem::path asset(const std::string& rel) { return source_dir() / "assets" / rel; }

/// A fresh scratch folder for one test, under the test's working directory. Its name carries the
/// process id: ctest runs each test in its own process, several at once, and tests that share a
/// fixture (an office written once per process) must not rewrite each other's files.
inline std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::current_path() / "scratch" / (name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::filesystem::path write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace officebot::test
