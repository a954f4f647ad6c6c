#pragma once
/// \file The report of a results folder: figures/*.png, report.md and a self-contained report.html
/// (images inlined as base64 data URIs), built only from results.json (+ provenance.json), so
/// `officebot report DIR` rebuilds it without re-running anything.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "officebot/lab/kind.hpp"
#include "officebot/lab/spec.hpp"

namespace officebot::lab {

/// What the app adds to the provenance: its command line and the versions of the libraries only
/// it links (Bullet, OpenCV, assimp, Eigen, OSMesa...).
struct AppInfo {
  std::string command;
  std::vector<std::pair<std::string, std::string>> versions;
};

/// Provenance of a run: git commit (`git rev-parse HEAD` in the experiment's folder, else
/// "unknown"), the plan's files with their SHA-256, the seeds, dependency versions (the lab's and
/// the app's), the machine (nproc, uname) and the start time. The runner adds wall time, jobs,
/// ranks and shard.
[[nodiscard]] nlohmann::json collect_provenance(const Plan& plan, const std::filesystem::path& experiment_file,
                                                const AppInfo& app);

/// Draws the figures and writes report.md, report.html and trials.csv in `dir` (each atomically), from
/// dir/results.json and dir/provenance.json. Each trial's video artefact (.mp4, .avi) is listed
/// under its experiment: embedded as an HTML5 <video> with a relative src (runs/<run>/video.mp4)
/// when its codec plays in browsers (H.264), else linked with the codec named. Throws std::runtime_error when results.json is
/// missing or not complete. A figure that cannot be drawn is reported in place (not fatal).
void write_report(const std::filesystem::path& dir, const Registry& registry);

/// The codec of an MP4 file's first track's first sample entry, from its bytes: "avc1" (H.264),
/// "mp4v" (MPEG-4 Part 2), ... (moov/trak/mdia/minf/stbl/stsd, ISO/IEC 14496-12 8.5.2); "" when
/// the file cannot be read or has no such box. The report says by it whether a trial's
/// video plays in a browser.
[[nodiscard]] std::string mp4_sample_entry(const std::filesystem::path& file);

/// Text with <, >, & and " escaped for HTML (element text and double-quoted attributes).
[[nodiscard]] std::string html_escape(const std::string& s);

/// Standard base64 (RFC 4648), for the inlined images.
[[nodiscard]] std::string base64(std::string_view bytes);

}  // namespace officebot::lab
