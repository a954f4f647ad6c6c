#pragma once
/// \file What the trial kinds need from a renderer: the robot's camera, camera noise, and the
/// video and replay files. This library links no renderer; `render::trial_media()`
/// (render/trial_media.hpp, OSMesa) provides one, and a test or a downstream project can give its
/// own (docs/architecture.md).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "officebot/robot/camera.hpp"
#include "officebot/robot/robot.hpp"
#include "officebot/sim/delivery.hpp"
#include "officebot/world/office.hpp"
#include "officebot/world/world.hpp"

namespace officebot::trials {

/// An observer that writes one artefact file when the episode is over.
class Recorder : public sim::DeliveryObserver {
 public:
  /// Completes the file. Throws std::runtime_error when it cannot be written.
  virtual void finish() = 0;
};

/// A trial's `video: true` file (docs/episode.md, "The video").
struct VideoRequest {
  std::filesystem::path file;
  int every = 4;         ///< steps per frame (`video_every`)
  std::string title;
};

/// A trial's `replay: true` page (docs/episode.md, "The replay").
struct ReplayRequest {
  std::filesystem::path file;
  int every = 20;        ///< steps per record (`replay_every`)
  int camera_every = 1;  ///< the episode's camera rate
  std::string title;
};

/// The light a trial's camera sees the office in (the trial parameters `lighting` and
/// `background`, docs/experiments.md §2).
struct CameraLight {
  std::string preset;      ///< a lighting preset (world::kLightingPresets); "": the office's `lighting:`
  std::string background;  ///< black, white, default or R,G,B; "": the office's (else the preset's)
  auto operator<=>(const CameraLight&) const = default;
};

/// The renderer's side of a trial. One instance serves every worker thread: each method is
/// called on the worker that uses what it returns, and returns something that thread owns.
class Media {
 public:
  virtual ~Media() = default;
  /// The robot's camera for episodes in `office` under `light` (made on the calling thread, used
  /// only there).
  [[nodiscard]] virtual std::unique_ptr<robot::CameraPort> camera(const world::OfficeModel& office, const CameraLight& light) const = 0;
  /// Throws std::invalid_argument saying what is wrong with the light's preset or background.
  virtual void check_light(const CameraLight& light) const = 0;
  /// The canonical text of a `camera_noise` value (a read-noise sigma in 8-bit levels, or an
  /// effects spec), "" when it changes nothing. Throws std::invalid_argument saying what is wrong.
  [[nodiscard]] virtual std::string camera_effects(const nlohmann::json& camera_noise) const = 0;
  /// A camera that adds `camera_noise` to every frame of `inner`, seeded by the trial's seed and
  /// the frame's index only; nullptr when the noise changes nothing.
  [[nodiscard]] virtual std::unique_ptr<robot::CameraPort> noisy_camera(robot::CameraPort& inner, const nlohmann::json& camera_noise,
                                                                        std::uint64_t seed) const = 0;
  /// The video of an episode in `world` (which outlives it).
  [[nodiscard]] virtual std::unique_ptr<Recorder> video(const world::World& world, const robot::RobotModel& model,
                                                        const VideoRequest& request) const = 0;
  /// The replay page of an episode in `world` (which outlives it).
  [[nodiscard]] virtual std::unique_ptr<Recorder> replay(const world::World& world, const ReplayRequest& request) const = 0;
};

}  // namespace officebot::trials
