#include "officebot/trials/offices.hpp"

#include <unistd.h>

#include <algorithm>
#include <random>
#include <sstream>
#include <vector>

#include "officebot/lab/files.hpp"

namespace officebot::trials {

namespace fs = std::filesystem;

std::string OfficeCatalogue::sha256(const fs::path& yaml) {
  const fs::path key = fs::weakly_canonical(yaml);
  {
    std::lock_guard lock(mutex_);
    if (auto it = sha_of_.find(key); it != sha_of_.end()) return it->second;
  }
  const std::string sha = lab::sha256_file(key);
  std::lock_guard lock(mutex_);
  sha_of_.emplace(key, sha);
  return sha;
}

OfficeCatalogue::~OfficeCatalogue() {
  std::error_code ec;
  if (!generated_root_.empty()) fs::remove_all(generated_root_, ec);
}

fs::path OfficeCatalogue::generated(const world::OfficeSpec& spec) {
  fs::path yaml;
  {
    std::lock_guard lock(generate_mutex_);
    if (generated_root_.empty()) {
      // One folder per catalogue (so per process): never a stale office of an older generator.
      std::random_device device;
      std::ostringstream name;
      name << "officebot-offices-" << ::getpid() << "-" << std::hex << device();
      generated_root_ = fs::temp_directory_path() / name.str();
    }
    yaml = world::cached_office(spec, generated_root_);
  }
  add(yaml);
  return yaml;
}

std::string OfficeCatalogue::add(const fs::path& yaml) {
  const std::string sha = sha256(yaml);
  std::lock_guard lock(mutex_);
  by_sha_.emplace(sha, fs::weakly_canonical(yaml));
  return sha;
}

std::optional<fs::path> OfficeCatalogue::find(const std::string& sha) {
  {
    std::lock_guard lock(mutex_);
    if (auto it = by_sha_.find(sha); it != by_sha_.end()) return it->second;
  }
  if (shipped_.empty()) return std::nullopt;
  // The shipped offices, in name order (several YAML files may share a mesh; any one will do).
  std::error_code ec;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(shipped_, ec)) {
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    if (sha256(f) != sha) continue;
    add(f);
    return fs::weakly_canonical(f);
  }
  return std::nullopt;
}

}  // namespace officebot::trials
