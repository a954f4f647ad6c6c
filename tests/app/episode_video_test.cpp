// Tests render/src/episode_video.cpp: the --video observer on real episodes (Bullet, OSMesa, OpenCV), its
// file read back with cv::VideoCapture — frame count, size, the camera panel against the frames
// the robot saw, text in the text strip, the robot's marker at its true pose — and the command
// line and lab parameters that ask for it, including bad paths that must leave nothing behind.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "officebot/trials/episode_setup.hpp"
#include "officebot/render/episode_video.hpp"
#include "lab_setup.hpp"
#include "officebot/core/error.hpp"
#include "officebot/lab/report.hpp"
#include "officebot/lab/spec.hpp"
#include "officebot/perception/doors.hpp"
#include "officebot/render/camera.hpp"
#include "officebot/sim/delivery.hpp"
#include "lab_support.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace officebot::render {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using officebot::test::officebot;
using officebot::test::Outcome;

std::vector<cv::Mat> decode(const fs::path& file) {
  cv::VideoCapture in(file.string(), cv::CAP_FFMPEG);
  std::vector<cv::Mat> frames;
  cv::Mat f;
  while (in.read(f)) frames.push_back(f.clone());
  return frames;
}

// The codec FFmpeg reads back (CAP_PROP_FOURCC) as four characters.
std::string fourcc_of(const fs::path& file) {
  cv::VideoCapture in(file.string(), cv::CAP_FFMPEG);
  const auto v = static_cast<unsigned>(in.get(cv::CAP_PROP_FOURCC));
  std::string s;
  for (int i = 0; i < 4; ++i) s += static_cast<char>((v >> (8 * i)) & 0xff);
  return s;
}

// Mean absolute difference (levels, over all channels) between a camera frame and the camera
// panel of a decoded video frame, sampled at the centre of each scale x scale block.
double camera_mad(const cv::Mat& bgr, const VideoLayout& l, const Image& seen, int scale) {
  double sum = 0;
  for (int y = 0; y < seen.height; ++y) {
    for (int x = 0; x < seen.width; ++x) {
      const auto& v = bgr.at<cv::Vec3b>(l.camera.y + scale * y + scale / 2, l.camera.x + scale * x + scale / 2);
      const std::uint8_t* s = seen.at(x, y);
      sum += std::abs(v[2] - s[0]) + std::abs(v[1] - s[1]) + std::abs(v[0] - s[2]);
    }
  }
  return sum / (3.0 * seen.width * seen.height);
}

// Text strip pixels brighter than the backdrop (40) by far: glyphs.
int bright_pixels(const cv::Mat& bgr, const VideoLayout::Box& b) {
  int n = 0;
  for (int y = b.y; y < b.y + b.height; ++y) {
    for (int x = b.x; x < b.x + b.width; ++x) {
      const auto& v = bgr.at<cv::Vec3b>(y, x);
      n += (v[0] + v[1] + v[2]) / 3 > 128 ? 1 : 0;
    }
  }
  return n;
}

// Keeps what the video should show at the steps it writes (K, 2K, ..., and the last).
class FramesSeen final : public sim::DeliveryObserver {
 public:
  explicit FramesSeen(int every) : every_(every) {}
  void on_step(const sim::DeliveryRecord& r) override {
    if (r.step % every_ != 0 && !r.last) return;
    steps.push_back(r.step);
    frames.push_back(*r.frame);
    poses.push_back(r.pose);
  }
  std::vector<long> steps;
  std::vector<Image> frames;
  std::vector<robot::Pose2> poses;

 private:
  int every_;
};

// A delivery 2 -> 1 from the corridor, capped at 200 steps, filmed every 7th step.
TEST(EpisodeVideo, EachFrameShowsTheCameraFrameOfItsStepTheTextAndTheRobotAtItsPose) {
  const auto dir = test::scratch("video_api");
  trials::Loaded l(trials::EpisodeFiles{test::asset("office/office.yaml"), test::asset("robots/khepera2.yaml"),
                        test::asset("networks/paper.yaml"), test::asset("networks/perception.yaml"), std::nullopt});
  const auto* start = l.office.start("corridor");
  ASSERT_NE(start, nullptr);
  world::World world(l.office);
  robot::Robot robot(l.model, world, {start->pose.x(), start->pose.y(), start->pose.z()});
  render::OsmesaCamera camera(l.office);
  const perception::DoorDetector detector(l.office, l.model, l.perception_config.detector);
  sim::FixedSubGoals goals = sim::FixedSubGoals::delivery(2, 1);
  VideoOptions o;
  o.every = 7;
  o.title = "test";
  EpisodeVideo video(world, l.model, dir / "run.mp4", o);
  FramesSeen seen(o.every);
  sim::DeliveryConfig config;
  config.max_steps = 200;
  const sim::DeliveryResult r = sim::run_delivery(
      {world, robot, camera, detector, *l.perceiver, l.modules, *l.primitives, goals}, {2, 1}, config, {&video, &seen});
  ASSERT_EQ(r.steps, 200);
  video.finish();

  // Steps 7, 14, ..., 196 and the last, 200: ceil(200 / 7) = 29 frames.
  EXPECT_EQ(video.frames(), 29);
  ASSERT_EQ(seen.steps.size(), 29u);
  EXPECT_EQ(seen.steps.front(), 7);
  EXPECT_EQ(seen.steps[27], 196);
  EXPECT_EQ(seen.steps.back(), 200);
  EXPECT_EQ(video.background_renders(), 1);  // nothing in the office changed
  // H.264: libavcodec59 (Debian 12) links libx264, so the preferred codec opens, with no warning.
  EXPECT_EQ(video.codec().fourcc, "avc1");
  EXPECT_TRUE(video.codec().plays_in_browsers);
  EXPECT_EQ(video.fallback_warning(), "");
  EXPECT_TRUE(fs::is_regular_file(dir / "run.mp4"));
  // ... and the file is H.264, read back by FFmpeg and by its MP4 sample entry.
  EXPECT_EQ(fourcc_of(dir / "run.mp4"), "avc1");
  EXPECT_EQ(lab::mp4_sample_entry(dir / "run.mp4"), "avc1");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);  // no temporary left

  // The layout: 160 x 120 x 3 = 480 x 360 beside the 478 x 366 top-down panel (280 px/m,
  // 12 px margins), text below; 982 x 520 used, rounded up to multiples of 16.
  const VideoLayout& lay = video.layout();
  EXPECT_EQ(lay.camera.width, 480);
  EXPECT_EQ(lay.camera.height, 360);
  EXPECT_EQ(lay.top_down.width, 478);
  EXPECT_EQ(lay.top_down.height, 366);
  EXPECT_EQ(lay.width, 992);
  EXPECT_EQ(lay.height, 528);

  const std::vector<cv::Mat> frames = decode(dir / "run.mp4");
  ASSERT_EQ(frames.size(), 29u);
  double worst = 0, nearest_other = 1e9;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    ASSERT_EQ(frames[i].cols, 992);
    ASSERT_EQ(frames[i].rows, 528);
    // The camera panel is the robot's frame of that step, up to the codec's loss.
    const double mad = camera_mad(frames[i], lay, seen.frames[i], 3);
    worst = std::max(worst, mad);
    // ... and nearer to it than to the robot's frame at any other filmed step (measured with mp4v: 2.5-3.1
    // levels from its own frame, at least 0.5 more from any other; H.264 is held to the same bounds).
    for (std::size_t j = 0; j < frames.size(); ++j) {
      if (j != i) nearest_other = std::min(nearest_other, camera_mad(frames[i], lay, seen.frames[j], 3) - mad);
    }
    // Text: five lines of labels and values, measured 3,050-3,300 pixels brighter than 128 (the
    // backdrop is 40, so an empty strip has none).
    EXPECT_GT(bright_pixels(frames[i], lay.text), 1500) << "frame " << i;
    // The robot's marker (a white disc, 0.035 m x 280 px/m = 9.8 px in radius) at its true pose:
    // white half a radius behind the centre (the heading line points ahead).
    const robot::Pose2& pose = seen.poses[i];
    const Eigen::Vector2d p = lay.view.to_pixel({pose.x - 0.0175 * std::cos(pose.theta), pose.y - 0.0175 * std::sin(pose.theta)});
    const auto& body = frames[i].at<cv::Vec3b>(lay.top_down.y + static_cast<int>(p.y()), lay.top_down.x + static_cast<int>(p.x()));
    for (int c = 0; c < 3; ++c) EXPECT_GT(body[c], 200) << "frame " << i << " channel " << c;
  }
  EXPECT_LT(worst, 4.0);
  EXPECT_GT(nearest_other, 0.2);  // measured 0.50
  // Above the text strip, between the panels, only the dark backdrop (40): nothing drawn there.
  const auto& gap = frames[0].at<cv::Vec3b>(lay.camera.y + 100, lay.camera.x + lay.camera.width + 4);
  EXPECT_NEAR(gap[1], 40, 6);
}

// The top-down background is rendered once, and again only when the office changes: a door that
// closes shows black from the next frame on.
TEST(EpisodeVideo, ADoorThatClosesRerendersTheBackgroundOnce) {
  const auto dir = test::scratch("video_door");
  const world::OfficeModel office = world::load_office(test::asset("office/office.yaml"));
  const robot::RobotModel model = robot::load_robot(test::asset("robots/khepera2.yaml"));
  world::World world(office);
  int door = -1;
  for (std::size_t i = 0; i < office.doors.size(); ++i) {
    if (office.doors[i].room == 4) door = static_cast<int>(i);
  }
  ASSERT_GE(door, 0);
  VideoOptions o;
  o.every = 1;
  EpisodeVideo video(world, model, dir / "door.mp4", o);
  sim::DeliveryRecord r;  // no camera frame: the panel says so
  r.pose = {0.10, 0.60, 0.0};
  for (long step = 1; step <= 4; ++step) {
    if (step == 3) world.set_door_open(door, false);
    r.step = step;
    r.last = step == 4;
    video.on_step(r);
    EXPECT_EQ(video.background_renders(), step < 3 ? 1 : 2) << "step " << step;
  }
  video.finish();
  const std::vector<cv::Mat> frames = decode(dir / "door.mp4");
  ASSERT_EQ(frames.size(), 4u);
  const VideoLayout& lay = video.layout();
  const Eigen::Vector2d p = lay.view.to_pixel(office.doors[static_cast<std::size_t>(door)].centre);
  const auto lintel = [&](int f) {
    return frames[static_cast<std::size_t>(f)].at<cv::Vec3b>(lay.top_down.y + static_cast<int>(p.y()),
                                                              lay.top_down.x + static_cast<int>(p.x()));
  };
  // Door 4's lintel: yellow while open (measured RGB 230, 198, 13), black once closed (0, 0, 0).
  EXPECT_GT(lintel(1)[2], 160);
  EXPECT_GT(lintel(1)[1], 140);
  EXPECT_LT(lintel(1)[0], 90);
  for (int c = 0; c < 3; ++c) EXPECT_LT(lintel(2)[c], 40) << "channel " << c;
}

TEST(EpisodeVideo, AVideoNotFinishedLeavesNoFileAndNoFolderItMade) {
  const auto dir = test::scratch("video_unfinished");
  const world::OfficeModel office = world::load_office(test::asset("office/office.yaml"));
  const robot::RobotModel model = robot::load_robot(test::asset("robots/khepera2.yaml"));
  world::World world(office);
  {
    EpisodeVideo video(world, model, dir / "a/b/run.avi");
    EXPECT_EQ(video.codec().fourcc, "MJPG");
    EXPECT_TRUE(fs::is_directory(dir / "a/b"));
  }
  EXPECT_FALSE(fs::exists(dir / "a"));
}

// H.264 forbidden (as where libavcodec lacks libx264): the .mp4 falls back to mp4v, says so on
// stderr and in fallback_warning(), and the file read back is MPEG-4 Part 2.
TEST(EpisodeVideo, WithoutH264AnMp4FallsBackToMp4vWithAWarning) {
  const auto dir = test::scratch("video_fallback");
  const world::OfficeModel office = world::load_office(test::asset("office/office.yaml"));
  const robot::RobotModel model = robot::load_robot(test::asset("robots/khepera2.yaml"));
  world::World world(office);
  VideoOptions o;
  o.every = 1;
  o.forbid = {"avc1"};
  o.quiet = true;
  EpisodeVideo video(world, model, dir / "old.mp4", o);
  EXPECT_EQ(video.codec().fourcc, "mp4v");
  EXPECT_FALSE(video.codec().plays_in_browsers);
  EXPECT_EQ(video.fallback_warning(), "warning: video " + (dir / "old.mp4").string() +
                                          ": H.264 ('avc1') is forbidden; writing MPEG-4 Part 2 ('mp4v'), which browsers "
                                          "do not play");
  sim::DeliveryRecord r;
  r.pose = {0.10, 0.60, 0.0};
  for (long step = 1; step <= 3; ++step) {
    r.step = step;
    r.last = step == 3;
    video.on_step(r);
  }
  video.finish();
  EXPECT_EQ(decode(dir / "old.mp4").size(), 3u);
  EXPECT_EQ(fourcc_of(dir / "old.mp4"), "mp4v");
  EXPECT_EQ(lab::mp4_sample_entry(dir / "old.mp4"), "mp4v");

  // Both of .mp4's codecs forbidden: nothing can be written, and nothing is left behind.
  o.forbid = {"avc1", "mp4v"};
  try {
    EpisodeVideo none(world, model, dir / "none/x.mp4", o);
    ADD_FAILURE() << "opened with every codec forbidden";
  } catch (const VideoError& e) {
    EXPECT_NE(std::string(e.what()).find("no codec of H.264 ('avc1') in MP4, else MPEG-4 Part 2 ('mp4v') could be used "
                                         "(H.264 ('avc1') is forbidden; MPEG-4 Part 2 ('mp4v') is forbidden)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "none"));
}

TEST(EpisodeVideo, PathsAreCheckedBeforeAnythingIsWritten) {
  const auto dir = test::scratch("video_paths");
  (void)test::write_file(dir / "file.txt", "x");
  EXPECT_EQ(video_path_problem(dir / "new/run.mp4"), "");
  EXPECT_EQ(video_path_problem(dir / "RUN.AVI"), "");
  EXPECT_NE(video_path_problem(dir / "run.mkv").find("unknown extension '.mkv'; expected .mp4"), std::string::npos);
  EXPECT_NE(video_path_problem(dir / "run").find("no extension"), std::string::npos);
  EXPECT_NE(video_path_problem(dir / "file.txt/run.mp4").find((dir / "file.txt").string() + " is not a folder"),
            std::string::npos);
  (void)fs::create_directories(dir / "d.mp4");
  EXPECT_NE(video_path_problem(dir / "d.mp4").find("is a folder"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "new"));
}

// --- the command line -------------------------------------------------------------------------

TEST(EpisodeVideoCli, ADeliveryOf200StepsGives50FramesOfTheLayoutsSize) {
  const auto dir = test::scratch("video_cli");
  const Outcome r = officebot("episode --from 2 --to 1 --max-steps 200 --out " + (dir / "out").string() + " --video " +
                              (dir / "v/run.mp4").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("(50 frames, H.264 ('avc1'))"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  const json summary = json::parse(test::read_file(dir / "out/summary.json"));
  EXPECT_EQ(summary.at("video").at("codec"), "avc1");
  EXPECT_EQ(summary.at("video").at("frames"), 50);
  EXPECT_EQ(summary.at("video").at("fallback_warning"), "");
  const std::vector<cv::Mat> frames = decode(dir / "v/run.mp4");
  ASSERT_EQ(frames.size(), 50u);  // steps 4, 8, ..., 200
  EXPECT_EQ(frames[0].cols, 992);
  EXPECT_EQ(frames[0].rows, 528);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "v"), fs::directory_iterator()), 1);
  EXPECT_TRUE(fs::is_regular_file(dir / "out/trace.csv"));
}

// OFFICEBOT_VIDEO_FORBID=avc1: today's mp4v, the warning on stderr and the codec in summary.json;
// an unknown codec there is bad input (exit 2, nothing written).
TEST(EpisodeVideoCli, ForbiddingH264WritesMp4vAndSaysSo) {
  const auto dir = test::scratch("video_cli_forbid");
  const std::string bin = std::string(OFFICEBOT_BIN) + " episode --from 2 --to 1 --max-steps 40 --quiet --out ";
  Outcome r = test::shell("OFFICEBOT_VIDEO_FORBID=avc1 " + bin + (dir / "out").string() + " --video " + (dir / "v.mp4").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: video " + (dir / "v.mp4").string() +
                          ": H.264 ('avc1') is forbidden; writing MPEG-4 Part 2 ('mp4v'), which browsers do not play"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("(10 frames, MPEG-4 Part 2 ('mp4v'))"), std::string::npos) << r.output;
  EXPECT_EQ(fourcc_of(dir / "v.mp4"), "mp4v");
  const json summary = json::parse(test::read_file(dir / "out/summary.json"));
  EXPECT_EQ(summary.at("video").at("codec"), "mp4v");
  EXPECT_EQ(summary.at("video").at("plays_in_browsers"), false);
  EXPECT_NE(summary.at("video").at("fallback_warning").get<std::string>().find("H.264 ('avc1') is forbidden"), std::string::npos);

  r = test::shell("OFFICEBOT_VIDEO_FORBID=h265 " + bin + (dir / "out2").string() + " --video " + (dir / "w.mp4").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("OFFICEBOT_VIDEO_FORBID: unknown codec 'h265'; expected some of avc1, mp4v, MJPG"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "out2"));
  EXPECT_FALSE(fs::exists(dir / "w.mp4"));
}

TEST(EpisodeVideoCli, APlannerEpisodeIsFilmedEveryKthStep) {
  const auto dir = test::scratch("video_cli_tasks");
  const std::string tasks = (test::source_dir() / "experiments/paper/tasks/table1.yaml").string();
  const Outcome r = officebot("episode --tasks " + tasks + " --max-steps 120 --video-every 8 --video-fps 10 --out " +
                              (dir / "out").string() + " --video " + (dir / "out/run.avi").string());
  ASSERT_EQ(r.code, 0) << r.output;
  cv::VideoCapture in((dir / "out/run.avi").string(), cv::CAP_FFMPEG);
  ASSERT_TRUE(in.isOpened());
  EXPECT_NEAR(in.get(cv::CAP_PROP_FPS), 10.0, 1e-6);
  EXPECT_EQ(decode(dir / "out/run.avi").size(), 15u);  // 120 / 8
}

TEST(EpisodeVideoCli, ABadVideoPathExitsTwoAndWritesNothing) {
  const auto dir = test::scratch("video_cli_bad");
  (void)test::write_file(dir / "file.txt", "x");
  const std::string base = "episode --from 2 --to 1 --max-steps 20 --out " + (dir / "out").string() + " --video ";
  Outcome r = officebot(base + (dir / "file.txt/run.mp4").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--video: '" + (dir / "file.txt/run.mp4").string() + "': " + (dir / "file.txt").string() +
                          " is not a folder"),
            std::string::npos)
      << r.output;
  r = officebot(base + (dir / "run.mkv").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown extension '.mkv'; expected .mp4 (H.264 ('avc1') in MP4, else MPEG-4 Part 2 ('mp4v')), "
                          ".avi"),
            std::string::npos)
      << r.output;
  r = officebot("episode --from 2 --to 1 --video-every 0 --video " + (dir / "run.mp4").string());
  EXPECT_EQ(r.code, 2) << r.output;
  r = officebot("episode --from 2 --to 1 --video-every 8 --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--video-every requires --video"), std::string::npos) << r.output;
  // Nothing: no output folder, no video, no temporary.
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  r = officebot("episode --help");
  EXPECT_EQ(r.code, 0);
  for (const char* o : {"--video", "--video-every", "--video-fps"}) EXPECT_NE(r.output.find(o), std::string::npos) << o;
}

// --- the lab's kinds --------------------------------------------------------------------------

fs::path experiment(const fs::path& dir, const std::string& kind, const std::string& params) {
  return app::test_support::lab_experiment(dir, "video", kind, params);
}

using app::test_support::run_lab;

TEST(EpisodeVideoLab, VideoTrueWritesVideoMp4AsAnArtefactOfBothKinds) {
  const auto dir = test::scratch("video_lab");
  const std::map<std::string, std::pair<std::string, std::size_t>> kinds{
      {"delivery", {"  from: 2\n  to: 1\n  max_steps: 120\n  video: true\n", 30}},  // 120 / 4
      {"tasks", {"  tasks: " + (test::source_dir() / "tests/data/lab/two_tasks.yaml").string() +
                     "\n  max_steps: 90\n  video: true\n  video_every: 9\n",
                 10}},  // 90 / 9
  };
  for (const auto& [kind, spec] : kinds) {
    const json results = app::test_support::run_lab(experiment(dir / kind, kind, spec.first), dir / kind / "out");
    const json& t = results.at("trials").at(0);
    EXPECT_EQ(t.at("artefacts"), json::parse(R"(["path.json", "video.mp4"])")) << kind;
    const fs::path run_dir = dir / kind / "out/runs" / t.at("run").get<std::string>();
    const std::vector<cv::Mat> frames = decode(run_dir / "video.mp4");
    EXPECT_EQ(frames.size(), spec.second) << kind;
    if (!frames.empty()) {
      EXPECT_EQ(frames[0].cols, 992) << kind;
    }
    EXPECT_EQ(lab::mp4_sample_entry(run_dir / "video.mp4"), "avc1") << kind;
    // The report embeds it: an HTML5 <video> with a src relative to the results folder, and a link in report.md.
    const std::string src = "runs/" + t.at("run").get<std::string>() + "/video.mp4";
    const std::string html = test::read_file(dir / kind / "out/report.html");
    EXPECT_NE(html.find("<h3>Videos</h3>"), std::string::npos) << kind;
    EXPECT_NE(html.find("<video controls preload=\"metadata\" src=\"" + src + "\"></video>"), std::string::npos) << kind;
    const std::string md = test::read_file(dir / kind / "out/report.md");
    const std::string label = t.at("variant").get<std::string>() + ", trial 0 (seed " +
                              std::to_string(t.at("seed").get<std::uint64_t>()) + ")";
    EXPECT_NE(md.find("- " + label + ": [" + src + "](" + src + ") (H.264)"), std::string::npos) << md;
  }
}

// A video that browsers do not play (mp4v, H.264 forbidden) is linked, not embedded, and the
// report says why; `officebot report` finds it again from the file's bytes.
TEST(EpisodeVideoLab, TheReportLinksAnMp4vVideoAndSaysBrowsersDoNotPlayIt) {
  const auto dir = test::scratch("video_lab_mp4v");
  const fs::path file = experiment(dir, "delivery", "  from: 2\n  to: 1\n  max_steps: 40\n  video: true\n");
  const std::string out = (dir / "out").string();
  const Outcome r = test::shell("OFFICEBOT_VIDEO_FORBID=avc1 " + std::string(OFFICEBOT_BIN) + " run " + file.string() +
                                " --out " + out + " --jobs 1");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("H.264 ('avc1') is forbidden; writing MPEG-4 Part 2 ('mp4v')"), std::string::npos) << r.output;
  const json results = json::parse(test::read_file(dir / "out/results.json"));
  const std::string src = "runs/" + results.at("trials").at(0).at("run").get<std::string>() + "/video.mp4";
  EXPECT_EQ(lab::mp4_sample_entry(dir / "out" / src), "mp4v");
  const std::string html = test::read_file(dir / "out/report.html");
  EXPECT_EQ(html.find("<video"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"" + src + "\">" + src + "</a> (codec 'mp4v': browsers do not play it; open it in a video "
                      "player)"),
            std::string::npos)
      << html;
}

TEST(EpisodeVideoLab, BadVideoParamsAreRefusedAtTheirLine) {
  const auto dir = test::scratch("video_lab_bad");
  lab::Registry registry;
  app::register_lab(registry);
  // Line 9 is "params:", so the third parameter is on line 12.
  const std::vector<std::tuple<std::string, int, std::string>> cases{
      {"  from: 2\n  to: 1\n  video: maybe\n", 12, "expected true or false for video, got 'maybe'"},
      // YAML 1.1's yes/on, and a quoted 'true': refused at load, not at run (they validated, then
      // the run failed on the string in results.json's params).
      {"  from: 2\n  to: 1\n  video: yes\n", 12, "expected true or false for video, got 'yes'"},
      {"  from: 2\n  to: 1\n  video: on\n", 12, "expected true or false for video, got 'on'"},
      {"  from: 2\n  to: 1\n  video: 'true'\n", 12, "expected true or false for video, got 'true'"},
      {"  from: 2\n  to: 1\n  trace: no\n", 12, "expected true or false for trace, got 'no'"},
      {"  from: 2\n  to: 1\n  video_every: 8\n", 12, "video_every is for video: true"},
      {"  from: 2\n  to: 1\n  video: true\n  video_every: 0\n", 13, "video_every: expected an integer in 1..100000"},
  };
  for (const auto& [params, line, what] : cases) {
    const fs::path file = experiment(dir, "delivery", params);
    try {
      (void)lab::load_plan(file, registry);
      ADD_FAILURE() << "accepted: " << params;
    } catch (const LoadError& e) {
      EXPECT_EQ(e.mark().line, line) << e.what();
      EXPECT_NE(e.message().find(what), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace officebot::render
