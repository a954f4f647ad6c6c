#pragma once
// `--replay`: replay.html, one self-contained page to scrub through an episode (docs/episode.md,
// "The replay"). A DeliveryObserver like the video: every N-th step (and the last) it keeps a
// record — the step, the true pose, the sub-goal, the winning module and behaviour, the
// arbitration's reason, the propositions that held, every module's activations — and the camera
// frame perception last got (JPEG, OpenCV's imencode). The page holds the office from above with
// the path (render::TopDownFigure, as trajectory.png draws it; PNG), the records and frames as
// one JSON blob in a <script type="application/json">, and inline CSS and JS: a slider and a play
// button over the records. Nothing is fetched: no network, no external script or stylesheet.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "officebot/sim/delivery.hpp"
#include "officebot/world/world.hpp"

namespace officebot::render {

/// The replay's format tag, in its JSON blob (docs/formats.md).
inline constexpr const char* kReplayFormat = "officebot-replay/1";

struct ReplayOptions {
  /// A record at steps N, 2N, 3N, ... and at the last step: ⌈steps / N⌉ records. 20 keeps a
  /// 12,000-step episode near 2.3 MB (docs/episode.md, "The replay").
  int every = 20;
  /// The episode's DeliveryConfig::camera_every: a record's frame was taken at the last step s
  /// <= its step with (s - 1) % camera_every == 0; a frame two records share is stored once.
  int camera_every = 1;
  int jpeg_quality = 85;               ///< of the camera frames (OpenCV's IMWRITE_JPEG_QUALITY, 0..100)
  std::string title;                   ///< the page's heading, e.g. "delivery 2 -> 1, seed 1"
};

/// Records an episode for its replay page. `world` must outlive it; its office is drawn from
/// above and its scene at the end (doors, lights, objects) when the page is made.
class EpisodeReplay final : public sim::DeliveryObserver {
 public:
  /// Throws std::invalid_argument for every < 1, camera_every < 1 or a quality outside 0..100.
  EpisodeReplay(const world::World& world, const ReplayOptions& options = {});
  ~EpisodeReplay() override;
  EpisodeReplay(EpisodeReplay&&) noexcept;
  EpisodeReplay& operator=(EpisodeReplay&&) noexcept;

  void on_step(const sim::DeliveryRecord& record) override;

  /// The page, from what was recorded (one OSMesa render of the office with the path).
  [[nodiscard]] std::string html();
  /// html() written atomically to `file` (a temporary beside it, renamed); returns its bytes.
  std::uintmax_t write(const std::filesystem::path& file);

  [[nodiscard]] long records() const noexcept;
  /// Camera frames stored (a frame two records share counts once).
  [[nodiscard]] long frames() const noexcept;
  [[nodiscard]] const ReplayOptions& options() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The JSON blob of a replay page (the text of its <script type="application/json"
/// id="replay-data">). Throws std::runtime_error when the page has none or it is not a replay.
[[nodiscard]] nlohmann::json replay_data(const std::string& html);

}  // namespace officebot::render
