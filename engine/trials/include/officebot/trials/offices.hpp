#pragma once
/// \file The offices the trial kinds ran in, found again by the SHA-256 of their YAML.
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "officebot/world/generate.hpp"

namespace officebot::trials {

/// The office files the trial kinds ran in, by the SHA-256 of their YAML, so that the trajectory
/// figure (drawn from results.json, which holds no machine-local paths) renders the same office.
/// The kinds add theirs when an experiment is validated; find() also looks at the shipped offices
/// (the folder given to the constructor, *.yaml), which is what `officebot report` and `merge`
/// rely on. Thread-safe.
class OfficeCatalogue {
 public:
  /// `shipped`: a folder of office files find() looks in (none: only the offices added).
  explicit OfficeCatalogue(std::filesystem::path shipped = {}) : shipped_(std::move(shipped)) {}
  OfficeCatalogue(const OfficeCatalogue&) = delete;
  OfficeCatalogue& operator=(const OfficeCatalogue&) = delete;
  /// Removes the folder of the offices generated() made.
  ~OfficeCatalogue();
  /// The office.yaml of a generated office (an experiment's `office: {corridor, rooms, seed}`),
  /// added to the catalogue. Made once per spec for the whole process (all threads share it) in a
  /// folder of this catalogue's own under the system's temporary folder, removed with the
  /// catalogue; other processes (MPI ranks, shards) make their own byte-identical copies.
  std::filesystem::path generated(const world::OfficeSpec& spec);
  /// Remembers the file; returns its SHA-256.
  std::string add(const std::filesystem::path& yaml);
  /// The SHA-256 of a file already added (computed once).
  [[nodiscard]] std::string sha256(const std::filesystem::path& yaml);
  [[nodiscard]] std::optional<std::filesystem::path> find(const std::string& sha256);

 private:
  std::filesystem::path shipped_;
  std::mutex mutex_;
  std::mutex generate_mutex_;               ///< held while an office is generated (not while hashing)
  std::filesystem::path generated_root_;    ///< empty until the first generated office
  std::map<std::string, std::filesystem::path> by_sha_;
  std::map<std::filesystem::path, std::string> sha_of_;
};

}  // namespace officebot::trials
