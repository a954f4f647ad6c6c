#pragma once
// `--video`: a video of an episode (docs/episode.md, "The video"). Each frame shows, left, the
// robot's camera frame of that step as perception got it (scaled up, nearest neighbour) and,
// right, the office from above (rendered by render::TopDownFigure when the video opens and again
// only when a door, a light or a parked object changes) with the path so far and the robot's
// pose; under both, the step, the simulated time, the sub-goal, the winning module, its
// behaviour, the arbitration's reason and the latest events. OpenCV's VideoWriter (FFmpeg)
// encodes; the file is written under a temporary name beside the target and renamed at finish().
// A format lists its codecs in order of preference: .mp4 is H.264 ('avc1', which browsers play)
// where FFmpeg's writer opens it, else MPEG-4 Part 2 ('mp4v') with a warning on stderr.
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "officebot/render/top_down.hpp"
#include "officebot/robot/robot.hpp"
#include "officebot/sim/delivery.hpp"
#include "officebot/world/world.hpp"

namespace officebot::render {

/// The colour of the i-th sub-goal of an episode, as trajectory.png and the video draw it.
[[nodiscard]] const world::Rgb& subgoal_colour(std::size_t index);

/// A codec a format may be written with.
struct VideoCodec {
  std::string fourcc;                  ///< four characters for cv::VideoWriter::fourcc, e.g. "avc1"
  std::string description;             ///< "H.264 ('avc1')"
  bool plays_in_browsers = false;      ///< an HTML5 <video> plays it (Chromium, Firefox, Safari)
};

/// A container, chosen by the file's extension, and the codecs it is tried with.
struct VideoFormat {
  std::string extension;               ///< ".mp4"
  std::vector<VideoCodec> codecs;      ///< in order of preference: the first whose writer opens is used
  std::string description;             ///< for --help and messages
};

/// The formats --video knows, the default (.mp4: H.264, else MPEG-4 Part 2) first.
[[nodiscard]] const std::vector<VideoFormat>& video_formats();
/// The format of `file`'s extension (case-insensitive), or nullptr.
[[nodiscard]] const VideoFormat* video_format_of(const std::filesystem::path& file);
/// "" when `file` may be written: a known extension, not a folder, and the nearest folder on its
/// path that exists is a writable folder (missing ones are made). Otherwise what is wrong, in
/// words for the user. Touches nothing.
[[nodiscard]] std::string video_path_problem(const std::filesystem::path& file);

/// The fourccs named in the environment variable OFFICEBOT_VIDEO_FORBID (comma-separated, e.g.
/// "avc1"), which no video is written with: how a run asks for today's codec, and how the
/// fallback is tested. Throws std::invalid_argument naming the known fourccs for an unknown one.
[[nodiscard]] std::vector<std::string> forbidden_video_codecs_from_environment();

/// The writer did not open, or the file could not be written or renamed into place.
class VideoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct VideoOptions {
  int every = 4;                       ///< a frame at steps K, 2K, 3K, ... and at the last step
  double fps = 30.0;                   ///< frames per second of the file (4 steps a frame: 3.75x real time)
  int camera_scale = 3;                ///< camera pixels -> video pixels (160 x 120 -> 480 x 360)
  double top_down_scale = 280.0;       ///< pixels per metre of the top-down panel (1.6 x 1.2 m -> 478 x 366)
  std::string title;                   ///< over the top-down panel, e.g. "delivery 2 -> 1, seed 1"
  /// Codecs not to try (fourccs), e.g. {"avc1"} for MPEG-4 Part 2 in an .mp4. Default: from
  /// OFFICEBOT_VIDEO_FORBID (forbidden_video_codecs_from_environment()).
  std::vector<std::string> forbid = forbidden_video_codecs_from_environment();
  bool quiet = false;                  ///< keep a fallback's warning off stderr (fallback_warning() still has it)
};

/// Where things are in a frame, in pixels from the top-left corner.
struct VideoLayout {
  struct Box {
    int x = 0, y = 0, width = 0, height = 0;
  };
  int width = 0, height = 0;           ///< the frame (multiples of 16, as the codecs like)
  Box camera;                          ///< the scaled camera frame
  Box top_down;                        ///< the top-down panel; view maps the world into it
  Box text;                            ///< the text strip under both
  render::TopDownView view;            ///< world -> pixel within the top-down panel
};

/// A DeliveryObserver writing the video. Opens the file in the constructor (throws VideoError
/// when the folder cannot be made or written, or the writer does not open); finish() completes
/// it. Destroyed without finish() (an episode that threw), it removes its temporary file.
class EpisodeVideo final : public sim::DeliveryObserver {
 public:
  /// `world` must outlive the video; its scene is read when a frame is written.
  EpisodeVideo(const world::World& world, const robot::RobotModel& model, const std::filesystem::path& file,
               const VideoOptions& options = {});
  ~EpisodeVideo() override;
  EpisodeVideo(EpisodeVideo&&) noexcept;             ///< a moved-from video may only be destroyed
  EpisodeVideo& operator=(EpisodeVideo&&) noexcept;

  void on_step(const sim::DeliveryRecord& record) override;
  /// Closes the file and renames it to its name. Throws VideoError when nothing was written.
  void finish();

  [[nodiscard]] long frames() const noexcept;
  [[nodiscard]] const VideoLayout& layout() const noexcept;
  [[nodiscard]] const VideoFormat& format() const noexcept;
  /// The codec the file is written with: the format's first that was not forbidden and opened.
  [[nodiscard]] const VideoCodec& codec() const noexcept;
  /// "" when the format's preferred codec was used; else the warning printed on stderr when the
  /// video opened, naming what was tried and why it was not used.
  [[nodiscard]] const std::string& fallback_warning() const noexcept;
  /// How often the top-down background was rendered (1 at the start, then once per change).
  [[nodiscard]] int background_renders() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace officebot::render
