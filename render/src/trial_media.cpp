#include "officebot/render/trial_media.hpp"

#include <optional>
#include <stdexcept>

#include "officebot/render/camera.hpp"
#include "officebot/render/episode_replay.hpp"
#include "officebot/render/episode_video.hpp"
#include "officebot/render/lighting.hpp"
#include "officebot/render/noisy_camera.hpp"

namespace officebot::render {
namespace {

class VideoRecorder final : public trials::Recorder {
 public:
  VideoRecorder(const world::World& world, const robot::RobotModel& model, const trials::VideoRequest& r)
      : video_(world, model, r.file, options(r)) {}
  void on_step(const sim::DeliveryRecord& record) override { video_.on_step(record); }
  void finish() override { video_.finish(); }

 private:
  static VideoOptions options(const trials::VideoRequest& r) {
    VideoOptions o;
    o.every = r.every;
    o.title = r.title;
    return o;
  }
  EpisodeVideo video_;
};

class ReplayRecorder final : public trials::Recorder {
 public:
  ReplayRecorder(const world::World& world, const trials::ReplayRequest& r) : file_(r.file), replay_(world, options(r)) {}
  void on_step(const sim::DeliveryRecord& record) override { replay_.on_step(record); }
  void finish() override { (void)replay_.write(file_); }

 private:
  static ReplayOptions options(const trials::ReplayRequest& r) {
    ReplayOptions o;
    o.every = r.every;
    o.camera_every = r.camera_every;
    o.title = r.title;
    return o;
  }
  std::filesystem::path file_;
  EpisodeReplay replay_;
};

// An OsmesaCamera per worker and office; the noise over the worker's camera, per trial.
class OsmesaMedia final : public trials::Media {
 public:
  std::unique_ptr<robot::CameraPort> camera(const world::OfficeModel& office, const trials::CameraLight& light) const override {
    // Empty preset and background: the office's own (choose_lighting is office_lighting then).
    return std::make_unique<OsmesaCamera>(office, choose_lighting(office, light.preset, light.background));
  }
  void check_light(const trials::CameraLight& light) const override {
    if (!light.preset.empty()) (void)lighting_preset(light.preset);
    if (!light.background.empty()) (void)parse_background(light.background);
  }
  std::string camera_effects(const nlohmann::json& value) const override {
    const CameraEffects e = camera_noise(value);
    return e.is_identity() ? std::string() : to_string(e);
  }
  std::unique_ptr<robot::CameraPort> noisy_camera(robot::CameraPort& inner, const nlohmann::json& value,
                                                  std::uint64_t seed) const override {
    const CameraEffects e = camera_noise(value);
    if (e.is_identity()) return nullptr;
    return std::make_unique<NoisyCamera>(inner, e, seed);
  }
  std::unique_ptr<trials::Recorder> video(const world::World& world, const robot::RobotModel& model,
                                          const trials::VideoRequest& request) const override {
    return std::make_unique<VideoRecorder>(world, model, request);
  }
  std::unique_ptr<trials::Recorder> replay(const world::World& world, const trials::ReplayRequest& request) const override {
    return std::make_unique<ReplayRecorder>(world, request);
  }
};

}  // namespace

std::shared_ptr<const trials::Media> trial_media() { return std::make_shared<OsmesaMedia>(); }

}  // namespace officebot::render
