#pragma once
/// \file Detector evaluation on labelled frame datasets (`officebot perceive`,
/// docs/perception-datasets.md): any door detector, called through a function, against the
/// ground truth written by `officebot frames`; precision and recall per door colour, bearing
/// error, closed-door detection rate, as functions of distance, viewing angle and camera-effect
/// level. Reads the dataset with OpenCV (imgcodecs) and nlohmann-json; no GL.
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "officebot/core/image.hpp"
#include "officebot/perception/doors.hpp"
#include "officebot/robot/camera.hpp"
#include "officebot/world/office.hpp"

namespace officebot::perception::eval {

/// A box in pixels: columns [x0, x1), rows [y0, y1); (0, 0) = the top-left corner of the image.
struct Box {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// What a detector reports for one door it sees.
struct Detection {
  bool closed = false;   ///< a closed (black) door; `room` is then not used
  int room = 0;          ///< the room whose door colour was seen (office room id)
  double bearing = 0;    ///< radians from the optical axis, positive left
  std::optional<Box> box;///< where it is in the image, if the detector says
  double distance = std::numeric_limits<double>::quiet_NaN();  ///< metres (horizontal), if the detector estimates it
};

/// A detector under test: an image in, detections out. Called once per image, from one thread.
using Detector = std::function<std::vector<Detection>(const Image&)>;

/// The camera a dataset was made with.
struct CameraModel {
  robot::CameraIntrinsics intrinsics;
  double height = 0.045;  ///< metres above the floor
  double pitch = 0;       ///< radians, positive looks up
  [[nodiscard]] double focal() const { return 0.5 * intrinsics.width / std::tan(0.5 * intrinsics.horizontal_fov); }
};

/// The builtin adapter over DoorDetector: one detection per room colour (its largest blob, with
/// its box) and one for the largest black blob (closed door, no box). Distance: the blob's lower
/// edge read as where the frame's posts stand on the floor (ground plane at camera.height,
/// camera.pitch); NaN when the blob touches the image's bottom edge or lies above the horizon.
[[nodiscard]] Detector builtin_detector(std::shared_ptr<const DoorDetector> detector, const CameraModel& camera);

/// A dataset category (COCO "categories"): an open door of one colour, or "closed door".
struct Category {
  int id = 0;
  std::string name;
  int room = 0;          ///< open-door categories: the room id whose colour it is
  bool closed = false;
  world::Rgb colour;
};

/// One door in view in one image (COCO "annotations" with our extra fields).
struct TruthDoor {
  int category = 0;
  int door = 0, room = 0;
  bool open = true;
  Box box;
  int pixels = 0;
  double visible_fraction = 1, truncation = 0, distance = 0, bearing = 0, viewing_angle = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< the doorway's centre (office frame, m; half the frame's height)
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();   ///< the door's normal, into its room
  double frame_height = 0;                             ///< metres
  int id = 0;                                          ///< the annotation's id
};

struct ImageTruth {
  int id = 0;
  std::string file;      ///< relative to the dataset folder
  std::string level;     ///< camera-effect level
  std::vector<TruthDoor> doors;
};

struct Level {
  std::string name, effects;  ///< effects as parse_effects writes them ("none", "gaussian_sigma=4,...")
};

/// What lit a dataset's frames (annotations.json "lighting").
struct DatasetLighting {
  std::string preset;     ///< render/lighting.hpp's name: default, flat, lambert, headlight, shadows, specular, dim
  world::Rgb background;  ///< colour above the walls
};

struct Dataset {
  std::filesystem::path dir;
  std::string office;
  DatasetLighting lighting;
  CameraModel camera;
  std::vector<Category> categories;
  std::vector<Level> levels;
  std::vector<ImageTruth> images;
  /// Rooms with their ids and colours (all DoorDetector needs), from the categories.
  [[nodiscard]] world::OfficeModel detector_office() const;
  [[nodiscard]] const Category* category(int id) const;
};

/// Reads DIR/annotations.json (format officebot-frames/2); throws std::runtime_error naming the
/// file, the entry and the field that is missing or of the wrong type, and what was expected.
/// Every field the evaluation uses is required (docs/perception-datasets.md lists them); none
/// is defaulted.
[[nodiscard]] Dataset load_dataset(const std::filesystem::path& dir);
/// Reads one image of the dataset as RGB; throws std::runtime_error if it cannot.
[[nodiscard]] Image load_image(const Dataset& dataset, const ImageTruth& image);

/// The matching rule and the bins (docs/perception-datasets.md).
struct EvalConfig {
  /// A door with fewer visible pixels than this share of the image is optional: found, it is
  /// neither a true nor a false positive; missed, not a false negative. 0.002 = the builtin
  /// detector's smallest blob (38 pixels at 160x120).
  double min_pixels_fraction = 0.002;
  /// A detection matches a door of its category when its column (its box's centre, else the
  /// column of its bearing) lies within the door's box widened by this many pixels each side.
  double column_margin = 2.0;
  std::vector<double> distance_edges{0.0, 0.1, 0.2, 0.3, 0.45, 0.6, 0.8, 1.0, 1.3, 2.0};  ///< metres
  /// Doors cut by the image edge by at most this share count in CategoryResult::bearing_whole.
  double whole_truncation = 0.05;
  std::vector<double> angle_edges_deg{0, 15, 30, 45, 60, 75, 90};                    ///< viewing angle
};

/// One frame's matching: indices into the detections and the image's doors.
struct FrameMatch {
  struct Pair {
    int detection = 0, truth = 0;
    double bearing_error = 0;  ///< radians, detection - truth, wrapped to (-pi, pi]
  };
  std::vector<Pair> matched;           ///< true positives (required doors)
  std::vector<int> false_positives;    ///< detections matching no door
  std::vector<int> missed;             ///< required doors no detection matched
  std::vector<int> optional_found;     ///< detections that matched an optional (tiny) door
};

/// The category of a detection in a dataset: the closed category, or the open-door category of
/// its room; 0 if the dataset has none (then the detection is a false positive).
[[nodiscard]] int category_of(const Dataset& dataset, const Detection& detection);

/// Greedy one-to-one matching per category, smallest |bearing error| first (ties: lower
/// detection, then lower door index), required doors before optional ones.
[[nodiscard]] FrameMatch match_frame(const Dataset& dataset, const ImageTruth& truth,
                                     const std::vector<Detection>& detections, const EvalConfig& config);

struct Counts {
  long tp = 0, fp = 0, fn = 0;
  /// NaN when undefined (no detections / no doors).
  [[nodiscard]] double precision() const { return tp + fp > 0 ? static_cast<double>(tp) / (tp + fp) : std::nan(""); }
  [[nodiscard]] double recall() const { return tp + fn > 0 ? static_cast<double>(tp) / (tp + fn) : std::nan(""); }
};

/// |bearing error| statistics over true positives, radians.
struct ErrorStats {
  long n = 0;
  double mean_abs = std::nan(""), median_abs = std::nan(""), rms = std::nan(""), p95_abs = std::nan("");
};

struct CategoryResult {
  Category category;
  Counts all;
  std::vector<Counts> by_distance;  ///< EvalConfig::distance_edges bins (false positives by their own distance, if any)
  std::vector<Counts> by_angle;     ///< EvalConfig::angle_edges_deg bins (true positives and misses only)
  ErrorStats bearing;        ///< every true positive
  ErrorStats bearing_whole;  ///< true positives of doors (nearly) whole in the image: the detector's own error
};

struct LevelResult {
  Level level;
  long images = 0;
  std::vector<CategoryResult> categories;  ///< dataset order: the colours, then "closed door"
  CategoryResult open_doors;               ///< every colour category together
  CategoryResult closed_doors;             ///< the closed category (recall = closed-door detection rate)
};

struct Evaluation {
  std::string detector;
  EvalConfig config;
  std::vector<LevelResult> levels;  ///< in the dataset's level order
};

/// Evaluates precomputed detections (detections[i] for dataset.images[i]).
[[nodiscard]] Evaluation evaluate(const Dataset& dataset, const std::vector<std::vector<Detection>>& detections,
                                  const EvalConfig& config = {}, const std::string& detector_name = "custom");
/// Runs `detector` on every image of the dataset, then evaluate().
[[nodiscard]] Evaluation evaluate_dataset(const Dataset& dataset, const Detector& detector, const EvalConfig& config = {},
                                          const std::string& detector_name = "custom");

/// detections.jsonl's text (docs/perception-datasets.md): one JSON object per line, per image in
/// dataset order: a row per detection ("row": "detection"; outcome tp, fp or optional; the
/// matched door's truth and the bearing error when it matched), then a row per required door no
/// detection matched ("row": "missed").
[[nodiscard]] std::string detections_jsonl(const Dataset& dataset, const std::vector<std::vector<Detection>>& detections,
                                           const EvalConfig& config = {});

/// The worst frames: images ranked by misses + false positives (then by the largest |bearing
/// error|), at most `max_frames` with at least one error, drawn at `scale`x with the truth boxes
/// (green: found, red: missed) and the detections (yellow: true positive, magenta: false
/// positive; a detection without a box as a line at its bearing) and a caption. Written as PNG
/// with OpenCV; returns the number of frames drawn (0: no error anywhere, and an image saying so).
int write_contact_sheet(const Dataset& dataset, const std::vector<std::vector<Detection>>& detections,
                        const EvalConfig& config, const std::filesystem::path& png, int max_frames = 24, int scale = 2);

/// perception.json's text (docs/perception-datasets.md); undefined ratios are null.
[[nodiscard]] std::string to_json(const Evaluation& evaluation, const Dataset& dataset);
/// A Markdown section for the experiment report: per level, per colour precision, recall and
/// bearing error, the closed-door detection rate, and the figures (paths as given).
[[nodiscard]] std::string report_markdown(const Evaluation& evaluation, const Dataset& dataset,
                                          const std::vector<std::string>& figures);

}  // namespace officebot::perception::eval
