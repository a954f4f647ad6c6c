#include "cli_common.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace officebot::app {

// The lookup order is written down in docs/install.md ("Where officebot finds its data"). Nothing
// of the build machine is compiled in: the build tree holds the same relative layout as an install
// (app/CMakeLists.txt links <build>/share/officebot/assets to the source tree's assets/).
std::filesystem::path assets_dir() {
  if (const char* env = std::getenv("OFFICEBOT_ASSETS"); env != nullptr && *env != '\0') return env;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return std::filesystem::path(OFFICEBOT_DATA_FROM_BINDIR) / "assets";
  return (exe.parent_path() / OFFICEBOT_DATA_FROM_BINDIR / "assets").lexically_normal();
}

std::string asset_label(const std::string& relative) { return "<assets>/" + relative; }

robot::Pose2 parse_pose(const std::string& text, const world::OfficeModel& office) {
  if (const auto* start = office.start(text)) return {start->pose.x(), start->pose.y(), start->pose.z()};
  std::vector<double> v;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      v.clear();
      break;
    }
  }
  if (v.size() != 3 || !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) {
    std::string names;
    for (const auto& s : office.starts) names += (names.empty() ? "" : ", ") + s.name;
    throw CLI::ValidationError("pose", "'" + text + "': expected x,y,heading (metres, metres, degrees) or a start pose of the office (" + names + ")");
  }
  return {v[0], v[1], v[2] * std::numbers::pi / 180.0};
}

void write_atomically(const std::filesystem::path& path, const std::string& text) {
  const auto tmp = path.parent_path() / ("." + path.filename().string() + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

void prepare_out_dir(const std::filesystem::path& dir) {
  if (std::filesystem::exists(dir) && !std::filesystem::is_directory(dir)) {
    throw std::runtime_error("--out " + dir.string() + " exists and is not a folder");
  }
  std::filesystem::create_directories(dir);
}

render::Lighting lighting_option(const world::OfficeModel& office, const std::string& lighting,
                                 const std::string& background) {
  try {
    if (!lighting.empty()) (void)render::lighting_preset(lighting);
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError("--lighting", e.what());
  }
  try {
    if (!background.empty()) (void)render::parse_background(background);
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError("--background", e.what());
  }
  return render::choose_lighting(office, lighting, background);
}

CLI::Option* add_gl_option(CLI::App& cmd, std::string& value) {
  return cmd.add_option("--gl", value,
                        "Off-screen GL backend: osmesa or egl (EGL surfaceless, Mesa's llvmpipe); "
                        "default: $OFFICEBOT_GL, else " + std::string(render::gl_backend_name(render::default_gl_backend())));
}

render::GlBackend gl_option(const std::string& value) {
  render::GlBackend backend = render::GlBackend::OSMesa;
  try {
    backend = value.empty() ? render::gl_backend_from_environment() : render::parse_gl_backend(value);
  } catch (const std::invalid_argument& e) {
    // The variable's message names it already (render::gl_backend_from_environment).
    throw value.empty() ? CLI::ValidationError(std::string(e.what())) : CLI::ValidationError("--gl", e.what());
  }
  // Before any context and any thread: GlContext() reads it (setenv is not thread-safe).
  ::setenv("OFFICEBOT_GL", render::gl_backend_name(backend), 1);
  if (backend == render::GlBackend::Egl) render::check_gl_backend(backend);
  return backend;
}

}  // namespace officebot::app
