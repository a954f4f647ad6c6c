#include "officebot/render/episode_video.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <system_error>

#include <unistd.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace officebot::render {

namespace fs = std::filesystem;

namespace {

// One colour per sub-goal of the sequence (trajectory.png's legend names them).
const world::Rgb kSubgoalColours[] = {
    {0.12f, 0.47f, 0.71f}, {1.00f, 0.50f, 0.05f}, {0.58f, 0.40f, 0.74f}, {0.84f, 0.15f, 0.16f},
    {0.17f, 0.63f, 0.17f}, {0.55f, 0.34f, 0.29f}, {0.89f, 0.47f, 0.76f}, {0.50f, 0.50f, 0.50f},
};
constexpr world::Rgb kNoSubgoal{0.1f, 0.1f, 0.1f};

// Layout, pixels.
constexpr int kPad = 8;             // around and between the panels
constexpr int kHeader = 22;         // the captions' band over the panels
constexpr int kLine = 22;           // text line pitch
constexpr int kLines = 5;
constexpr int kLabelColumn = 96;    // values start here within the text strip
constexpr int kTopDownMargin = 12;  // the top-down figure's margin (no legend, no scale bar)
constexpr double kFontScale = 0.5;  // Hershey simplex: about 10 px a character
constexpr double kEventsHoldSeconds = 2.0;  // of video: an event stays on screen this long
constexpr double kObjectMoved = 0.003;      // m: a parked object moved this far re-renders the background
constexpr double kHiddenDepth = -10.0;      // m: carried objects are moved below the figure's depth range

// BGR, as OpenCV draws and the writer takes them.
const cv::Scalar kBackdrop(40, 40, 40);
const cv::Scalar kCaption(190, 190, 190);
const cv::Scalar kLabelInk(150, 150, 150);
const cv::Scalar kValueInk(240, 240, 240);
const cv::Scalar kEventInk(60, 210, 250);  // amber
const cv::Scalar kRobotFill(255, 255, 255);
const cv::Scalar kRobotOutline(25, 25, 25);
const cv::Scalar kHeading(30, 30, 210);
const cv::Scalar kHeld(20, 140, 240);

constexpr int kShift = 4;  // OpenCV's fixed-point drawing: coordinates × 16
constexpr double kOne = 1 << kShift;

int round_up16(int v) { return (v + 15) / 16 * 16; }

cv::Scalar bgr(const world::Rgb& c) {
  const auto byte = [](float v) { return std::clamp(std::lround(v * 255.0f), 0L, 255L); };
  return {static_cast<double>(byte(c.b)), static_cast<double>(byte(c.g)), static_cast<double>(byte(c.r))};
}

cv::Rect rect(const VideoLayout::Box& b) { return {b.x, b.y, b.width, b.height}; }

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Shortens `text` with "..." until it fits `width` pixels.
std::string fitted(const std::string& text, int width) {
  int base = 0;
  if (cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, kFontScale, 1, &base).width <= width) return text;
  std::string s = text;
  while (!s.empty() && cv::getTextSize(s + "...", cv::FONT_HERSHEY_SIMPLEX, kFontScale, 1, &base).width > width) s.pop_back();
  return s + "...";
}

void text(cv::Mat& img, const std::string& s, int x, int baseline, const cv::Scalar& ink, int width) {
  if (width <= 0) return;
  cv::putText(img, fitted(s, width), {x, baseline}, cv::FONT_HERSHEY_SIMPLEX, kFontScale, ink, 1, cv::LINE_AA);
}

// The scene as the top-down background shows it: carried objects left out (the robot's marker
// says it holds one), everything else as it is.
world::SceneState visible_scene(const world::World& world) {
  world::SceneState s = world.scene();
  for (std::size_t i = 0; i < s.object_motion.size(); ++i) {
    if (!world.object_carried(static_cast<int>(i))) continue;
    s.object_motion[i] = Eigen::Isometry3d::Identity();
    s.object_motion[i].translation().z() = kHiddenDepth;
  }
  return s;
}

bool same_picture(const world::SceneState& a, const world::SceneState& b) {
  if (a.door_open != b.door_open || a.light_on != b.light_on || a.object_motion.size() != b.object_motion.size()) return false;
  for (std::size_t i = 0; i < a.object_motion.size(); ++i) {
    if ((a.object_motion[i].translation() - b.object_motion[i].translation()).norm() > kObjectMoved) return false;
  }
  return true;
}

}  // namespace

const world::Rgb& subgoal_colour(std::size_t index) { return kSubgoalColours[index % std::size(kSubgoalColours)]; }

// --- formats and paths ------------------------------------------------------------------------

const std::vector<VideoFormat>& video_formats() {
  // All open with Debian 12's OpenCV 4.6 + FFmpeg 5.1, headless: H.264 through libx264 (which
  // libavcodec59 links), MPEG-4 Part 2 and Motion JPEG through FFmpeg's own encoders. H.264 costs
  // several times as much a frame as mp4v (officebot bench, [video]; docs/performance.md).
  static const std::vector<VideoFormat> formats{
      {".mp4",
       {{"avc1", "H.264 ('avc1')", true}, {"mp4v", "MPEG-4 Part 2 ('mp4v')", false}},
       "H.264 ('avc1') in MP4, else MPEG-4 Part 2 ('mp4v')"},
      {".avi", {{"MJPG", "Motion JPEG ('MJPG')", false}}, "Motion JPEG ('MJPG') in AVI"},
  };
  return formats;
}

std::vector<std::string> forbidden_video_codecs_from_environment() {
  const char* env = std::getenv("OFFICEBOT_VIDEO_FORBID");
  std::vector<std::string> out;
  if (env == nullptr) return out;
  std::string known;
  for (const auto& f : video_formats()) {
    for (const auto& c : f.codecs) known += (known.empty() ? "" : ", ") + c.fourcc;
  }
  const std::string text = env;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string name = text.substr(at, comma - at);
    at = comma + 1;
    if (name.empty()) continue;
    bool found = false;
    for (const auto& f : video_formats()) {
      for (const auto& c : f.codecs) found = found || c.fourcc == name;
    }
    if (!found) throw std::invalid_argument("OFFICEBOT_VIDEO_FORBID: unknown codec '" + name + "'; expected some of " + known);
    out.push_back(name);
  }
  return out;
}

const VideoFormat* video_format_of(const fs::path& file) {
  const std::string ext = lower(file.extension().string());
  for (const auto& f : video_formats()) {
    if (f.extension == ext) return &f;
  }
  return nullptr;
}

std::string video_path_problem(const fs::path& file) {
  if (video_format_of(file) == nullptr) {
    std::string known;
    for (const auto& f : video_formats()) known += (known.empty() ? "" : ", ") + f.extension + " (" + f.description + ")";
    const std::string ext = file.extension().string();
    return "'" + file.string() + "': " + (ext.empty() ? std::string("no extension") : "unknown extension '" + ext + "'") +
           "; expected " + known;
  }
  std::error_code ec;
  if (fs::is_directory(file, ec)) return "'" + file.string() + "' is a folder";
  // The nearest folder on the path that exists must be a folder we may write in.
  fs::path dir = fs::absolute(file, ec).parent_path();
  while (!dir.empty() && !fs::exists(dir, ec)) {
    if (dir == dir.parent_path()) break;
    dir = dir.parent_path();
  }
  if (!fs::is_directory(dir, ec)) return "'" + file.string() + "': " + dir.string() + " is not a folder";
  if (::access(dir.c_str(), W_OK | X_OK) != 0) return "'" + file.string() + "': cannot write in " + dir.string();
  return "";
}

// --- the video --------------------------------------------------------------------------------

struct EpisodeVideo::Impl {
  const world::World& world;
  VideoOptions options;
  const VideoFormat* format = nullptr;
  const VideoCodec* codec = nullptr;
  std::string fallback_warning;
  double robot_radius;
  render::TopDownFigure figure;
  VideoLayout layout;

  fs::path file, temporary;
  std::vector<fs::path> made_folders;  // made for the file, removed again if it is never finished
  cv::VideoWriter writer;
  bool done = false;
  long frames = 0;
  int background_renders = 0;

  world::SceneState background_scene;
  cv::Mat background;   // the office from above, BGR
  cv::Mat path_canvas;  // the background with the path drawn so far
  std::vector<cv::Point> path;        // robot positions, fixed point (kShift) in the panel
  std::vector<int> path_subgoal;      // per segment: the sub-goal's index in the sequence (-1 none)
  std::size_t drawn = 0;              // segments drawn on path_canvas
  int subgoal = -1;
  std::string subgoal_label;

  struct Event {
    long frame;  // the frame it first showed on
    std::string text;
  };
  std::deque<Event> events;  // the newest last; those older than kEventsHoldSeconds of video are dropped

  cv::Mat frame, camera_bgr;

  static render::TopDownOptions figure_options(const VideoOptions& o) {
    render::TopDownOptions f;
    f.pixels_per_metre = o.top_down_scale;
    f.margin = kTopDownMargin;
    f.legend_width = 0;
    f.scale_bar = false;
    f.line_width = 2.0f;
    return f;
  }

  Impl(const world::World& w, const robot::RobotModel& model, const fs::path& target, const VideoOptions& o)
      : world(w), options(o), format(video_format_of(target)), robot_radius(model.radius),
        figure(w.office(), figure_options(o)), file(target) {
    if (format == nullptr) throw VideoError(video_path_problem(target));
    if (options.every < 1) throw std::invalid_argument("VideoOptions::every must be at least 1");
    if (!(options.fps > 0)) throw std::invalid_argument("VideoOptions::fps must be positive");
    if (options.camera_scale < 1) throw std::invalid_argument("VideoOptions::camera_scale must be at least 1");

    // Layout: the camera and the top-down panel side by side under their captions, text below.
    const render::TopDownView& view = figure.view();
    layout.view = view;
    layout.camera = {kPad, kPad + kHeader, model.camera.width * options.camera_scale, model.camera.height * options.camera_scale};
    layout.top_down = {layout.camera.x + layout.camera.width + kPad, layout.camera.y, view.width(), view.height()};
    const int panels = std::max(layout.camera.height, layout.top_down.height);
    const int used_width = layout.top_down.x + layout.top_down.width + kPad;
    layout.text = {kPad, layout.camera.y + panels + kPad, used_width - 2 * kPad, kLines * kLine + 6};
    layout.width = round_up16(used_width);
    layout.height = round_up16(layout.text.y + layout.text.height + kPad);
    frame = cv::Mat(layout.height, layout.width, CV_8UC3, kBackdrop);
    text(frame, "camera (as the robot saw it, x" + std::to_string(options.camera_scale) + ")", layout.camera.x,
         kPad + kHeader - 7, kCaption, layout.camera.width);
    text(frame, options.title.empty() ? "office from above (true pose)" : options.title, layout.top_down.x,
         kPad + kHeader - 7, kCaption, layout.top_down.width);
    render_background();
    try {
      open_writer();
    } catch (...) {
      discard();  // a throwing constructor runs no destructor
      throw;
    }
  }

  ~Impl() {
    if (!done) discard();
  }

  // Nothing partial stays behind: the temporary, and the folders made for it if still empty.
  void discard() noexcept {
    writer.release();
    std::error_code ignored;
    if (!temporary.empty()) fs::remove(temporary, ignored);
    for (auto it = made_folders.rbegin(); it != made_folders.rend(); ++it) fs::remove(*it, ignored);
  }

  void open_writer() {
    // Missing folders are made (like --out), and removed again if the writer does not open.
    std::error_code ec;
    const fs::path dir = fs::absolute(file, ec).parent_path();
    for (fs::path d = dir; !d.empty() && !fs::exists(d, ec); d = d.parent_path()) {
      made_folders.insert(made_folders.begin(), d);
      if (d == d.parent_path()) break;
    }
    fs::create_directories(dir, ec);
    if (ec) throw VideoError("cannot write video " + file.string() + ": cannot make folder " + dir.string() + ": " + ec.message());
    // The temporary keeps the extension: FFmpeg picks the container by it.
    static std::atomic<unsigned> counter{0};
    temporary = file;
    temporary += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++) + format->extension;
    // FFmpeg's own open failure is silent: probe the folder with a plain file first.
    if (!std::ofstream(temporary, std::ios::binary | std::ios::trunc)) {
      throw VideoError("cannot write video " + file.string() + ": cannot create a file in " + dir.string());
    }
    // The format's codecs in order; the first not forbidden whose writer opens is used. What was
    // passed over is said once on stderr (and kept: fallback_warning()).
    std::string passed_over;
    for (const auto& c : format->codecs) {
      const auto& f = c.fourcc;
      if (std::find(options.forbid.begin(), options.forbid.end(), f) != options.forbid.end()) {
        passed_over += (passed_over.empty() ? "" : "; ") + c.description + " is forbidden";
        continue;
      }
      if (writer.open(temporary.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc(f[0], f[1], f[2], f[3]), options.fps,
                      cv::Size(layout.width, layout.height), true) &&
          writer.isOpened()) {
        codec = &c;
        break;
      }
      writer.release();
      passed_over += (passed_over.empty() ? "" : "; ") + c.description + " did not open in OpenCV's FFmpeg writer";
    }
    if (codec == nullptr) {
      throw VideoError("cannot write video " + file.string() + ": no codec of " + format->description + " could be used (" +
                       passed_over + "), " + std::to_string(layout.width) + " x " + std::to_string(layout.height) +
                       " at " + std::to_string(options.fps) + " fps (see cv::getBuildInformation(): Video I/O)");
    }
    if (!passed_over.empty()) {
      fallback_warning = "warning: video " + file.string() + ": " + passed_over + "; writing " + codec->description +
                         (codec->plays_in_browsers ? "" : ", which browsers do not play");
      if (!options.quiet) std::fprintf(stderr, "%s\n", fallback_warning.c_str());
    }
  }

  // The office from above in the scene as it is now (one OSMesa render), then the path so far on it.
  void render_background() {
    background_scene = visible_scene(world);
    const Image img = figure.render({}, background_scene);
    const cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<std::uint8_t*>(img.rgb.data()));
    cv::cvtColor(rgb, background, cv::COLOR_RGB2BGR);
    path_canvas = background.clone();
    drawn = 0;
    ++background_renders;
  }

  cv::Point to_panel(double x, double y) const {
    // TopDownView: pixel (i, j) covers [i, i+1); OpenCV's pixel centres are the integers.
    const Eigen::Vector2d p = layout.view.to_pixel({x, y});
    return {static_cast<int>(std::lround((p.x() - 0.5) * kOne)), static_cast<int>(std::lround((p.y() - 0.5) * kOne))};
  }

  void draw_new_segments() {
    for (; drawn + 1 < path.size(); ++drawn) {
      const int s = path_subgoal[drawn];
      const cv::Scalar ink = bgr(s < 0 ? kNoSubgoal : subgoal_colour(static_cast<std::size_t>(s)));
      cv::line(path_canvas, path[drawn], path[drawn + 1], ink, 2, cv::LINE_AA, kShift);
    }
  }

  void on_step(const sim::DeliveryRecord& r) {
    if (!r.subgoal.empty() && r.subgoal != subgoal_label) ++subgoal;
    subgoal_label = r.subgoal;
    const cv::Point at = to_panel(r.pose.x, r.pose.y);
    if (!path.empty()) path_subgoal.push_back(r.subgoal.empty() ? -1 : subgoal);
    path.push_back(at);
    for (const auto& e : r.events) events.push_back({frames, e + " (" + std::to_string(r.step) + ")"});
    if (r.step % options.every == 0 || r.last) write_frame(r);
  }

  void write_frame(const sim::DeliveryRecord& r) {
    // Right: the background (again only if the office changed), the path, the robot.
    if (!same_picture(background_scene, visible_scene(world))) render_background();
    draw_new_segments();
    cv::Mat panel = frame(rect(layout.top_down));
    path_canvas.copyTo(panel);
    const cv::Point c = to_panel(r.pose.x, r.pose.y);
    const int radius = static_cast<int>(std::lround(robot_radius * layout.view.pixels_per_metre() * kOne));
    cv::circle(panel, c, radius, kRobotFill, cv::FILLED, cv::LINE_AA, kShift);
    cv::circle(panel, c, radius, kRobotOutline, 2, cv::LINE_AA, kShift);
    const cv::Point nose(c.x + static_cast<int>(std::lround(std::cos(r.pose.theta) * radius * 1.6)),
                         c.y - static_cast<int>(std::lround(std::sin(r.pose.theta) * radius * 1.6)));
    cv::line(panel, c, nose, kHeading, 2, cv::LINE_AA, kShift);
    if (r.held) cv::circle(panel, c, radius / 3, kHeld, cv::FILLED, cv::LINE_AA, kShift);

    // Left: the camera frame, nearest neighbour.
    cv::Mat cam = frame(rect(layout.camera));
    if (r.frame != nullptr && !r.frame->empty()) {
      const cv::Mat rgb(r.frame->height, r.frame->width, CV_8UC3, const_cast<std::uint8_t*>(r.frame->rgb.data()));
      cv::cvtColor(rgb, camera_bgr, cv::COLOR_RGB2BGR);
      cv::resize(camera_bgr, cam, cam.size(), 0, 0, cv::INTER_NEAREST);
    } else {
      cam.setTo(kBackdrop);
      text(frame, "no camera frame", layout.camera.x + 10, layout.camera.y + 30, kCaption, layout.camera.width - 20);
    }

    // Below: what the robot is doing.
    // Events of the steps since the last frame and of the last two seconds of video, newest first
    // (a long line loses the oldest).
    const long hold = std::max(1L, std::lround(kEventsHoldSeconds * options.fps));
    while (!events.empty() && frames - events.front().frame >= hold) events.pop_front();
    std::string events_line;
    for (auto it = events.rbegin(); it != events.rend(); ++it) events_line += (events_line.empty() ? "" : "; ") + it->text;
    frame(rect(layout.text)).setTo(kBackdrop);
    const int x = layout.text.x, w = layout.text.width - kLabelColumn;
    int y = layout.text.y + kLine - 6;
    char buf[160];
    const auto row = [&](const char* label, const std::string& value, const cv::Scalar& ink) {
      text(frame, label, x, y, kLabelInk, kLabelColumn - 6);
      text(frame, value, x + kLabelColumn, y, ink, w);
      y += kLine;
    };
    std::snprintf(buf, sizeof buf, "%ld    t %.2f s    room %d (believed %d)%s", r.step, r.time, r.room, r.believed_room,
                  r.held ? "    holding an object" : "");
    row("step", buf, kValueInk);
    row("sub-goal", r.subgoal.empty() ? "-" : r.subgoal, kValueInk);
    const int half = w / 2;
    text(frame, "module", x, y, kLabelInk, kLabelColumn - 6);
    text(frame, r.module.empty() ? "-" : r.module, x + kLabelColumn, y, kValueInk, half - kLabelColumn - 6);
    text(frame, "behaviour", x + half, y, kLabelInk, kLabelColumn - 6);
    text(frame, r.behaviour.empty() ? "-" : r.behaviour, x + half + kLabelColumn, y, kValueInk, w - half);
    y += kLine;
    row("why", r.why.empty() ? "-" : r.why, kValueInk);
    row("events", events_line.empty() ? "-" : events_line, events_line.empty() ? kValueInk : kEventInk);

    writer.write(frame);
    ++frames;
  }

  void finish() {
    if (done) return;
    writer.release();
    std::error_code ec;
    const auto size = fs::file_size(temporary, ec);
    if (ec || size == 0 || frames == 0) {
      throw VideoError("cannot write video " + file.string() + ": " +
                       (frames == 0 ? std::string("no frame was written") : "the encoder wrote nothing to " + temporary.string()));
    }
    fs::rename(temporary, file, ec);
    if (ec) throw VideoError("cannot write video " + file.string() + ": rename failed: " + ec.message());
    done = true;
  }
};

EpisodeVideo::EpisodeVideo(const world::World& world, const robot::RobotModel& model, const fs::path& file,
                           const VideoOptions& options)
    : impl_(std::make_unique<Impl>(world, model, file, options)) {}
EpisodeVideo::~EpisodeVideo() = default;
EpisodeVideo::EpisodeVideo(EpisodeVideo&&) noexcept = default;
EpisodeVideo& EpisodeVideo::operator=(EpisodeVideo&&) noexcept = default;

void EpisodeVideo::on_step(const sim::DeliveryRecord& record) { impl_->on_step(record); }
void EpisodeVideo::finish() { impl_->finish(); }
long EpisodeVideo::frames() const noexcept { return impl_->frames; }
const VideoLayout& EpisodeVideo::layout() const noexcept { return impl_->layout; }
const VideoFormat& EpisodeVideo::format() const noexcept { return *impl_->format; }
const VideoCodec& EpisodeVideo::codec() const noexcept { return *impl_->codec; }
const std::string& EpisodeVideo::fallback_warning() const noexcept { return impl_->fallback_warning; }
int EpisodeVideo::background_renders() const noexcept { return impl_->background_renders; }

}  // namespace officebot::render
