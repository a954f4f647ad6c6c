// Provenance: commit, files, seeds, versions, machine.
#include <array>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <sys/utsname.h>
#include <thread>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "officebot/lab/charts.hpp"
#include "officebot/lab/report.hpp"

#ifdef OFFICEBOT_HAVE_MPI
#include <mpi.h>
#endif

namespace officebot::lab {
namespace {

// The first line a shell command prints ("" when it fails).
std::string first_line(const std::string& cmd) {
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return "";
  std::array<char, 256> buf{};
  std::string out;
  if (std::fgets(buf.data(), buf.size(), p) != nullptr) out = buf.data();
  const int status = pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return status == 0 ? out : "";
}

std::string quoted(const std::string& path) {
  std::string out = "'";
  for (char c : path) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

nlohmann::json collect_provenance(const Plan& plan, const std::filesystem::path& experiment_file, const AppInfo& app) {
  nlohmann::json p;
  const std::string folder = quoted(experiment_file.parent_path().empty() ? "." : experiment_file.parent_path().string());
  std::string commit = first_line("git -C " + folder + " rev-parse HEAD 2>/dev/null");
  if (commit.empty()) {
    commit = "unknown";
  } else if (!first_line("git -C " + folder + " status --porcelain --untracked-files=no 2>/dev/null | head -n 1").empty()) {
    commit += " (with uncommitted changes)";
  }
  p["commit"] = commit;
  p["command"] = app.command;
  p["experiment_file"] = experiment_file.filename().string();
  p["files"] = nlohmann::json::array();
  for (const auto& f : plan.files) p["files"].push_back({{"path", f.path}, {"sha256", f.sha256}});
  p["hash"] = "SHA-256 of each file's bytes";
  p["seeds"] = nlohmann::json::array();
  for (const auto& e : plan.experiments) {
    p["seeds"].push_back({{"experiment", e.name}, {"seed", e.seed}, {"repetitions", e.repetitions},
                          {"trial_seed", "Rng(seed).derive(index)"}});
  }
  nlohmann::json v = nlohmann::json::object();
  v["officebot"] = OFFICEBOT_LAB_VERSION_STRING;
  v["yaml-cpp"] = OFFICEBOT_YAMLCPP_VERSION;
  v["PLplot"] = charts::plplot_version();
  v["nlohmann_json"] = std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." + std::to_string(NLOHMANN_JSON_VERSION_MINOR) +
                       "." + std::to_string(NLOHMANN_JSON_VERSION_PATCH);
#ifdef OFFICEBOT_HAVE_MPI
  char lib[MPI_MAX_LIBRARY_VERSION_STRING] = {};
  int len = 0;
  MPI_Get_library_version(lib, &len);
  std::string mpi(lib, static_cast<std::size_t>(len));
  if (const auto nl = mpi.find_first_of(",\n"); nl != std::string::npos) mpi.resize(nl);
  v["MPI"] = mpi;
#else
  v["MPI"] = "not built in";
#endif
  v["compiler"] = std::string("GCC ") + __VERSION__;
  for (const auto& [name, version] : app.versions) v[name] = version;
  p["versions"] = v;
  utsname u{};
  std::string uname = "unknown";
  if (::uname(&u) == 0) uname = std::string(u.sysname) + " " + u.release + " " + u.machine;
  p["machine"] = {{"nproc", std::thread::hardware_concurrency()}, {"uname", uname}};
  const std::time_t now = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  p["started_utc"] = buf;
  return p;
}

}  // namespace officebot::lab
