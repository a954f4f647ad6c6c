#include "officebot/perception/eval.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace officebot::perception::eval {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = 180.0 / kPi;

double wrap(double a) { return std::remainder(a, 2 * kPi); }

// The detection's column: its box's centre, else where its bearing points.
double column_of(const Detection& d, const CameraModel& camera) {
  if (d.box) return 0.5 * (d.box->x0 + d.box->x1);
  return 0.5 * camera.intrinsics.width - camera.focal() * std::tan(d.bearing);
}

int bin_of(const std::vector<double>& edges, double v) {
  if (!std::isfinite(v) || edges.size() < 2 || v < edges.front() || v > edges.back()) return -1;
  for (std::size_t i = 0; i + 1 < edges.size(); ++i)
    if (v < edges[i + 1] || i + 2 == edges.size()) return static_cast<int>(i);
  return -1;
}

ErrorStats stats_of(std::vector<double> abs_errors) {
  ErrorStats s;
  s.n = static_cast<long>(abs_errors.size());
  if (abs_errors.empty()) return s;
  std::sort(abs_errors.begin(), abs_errors.end());
  double sum = 0, sq = 0;
  for (double e : abs_errors) {
    sum += e;
    sq += e * e;
  }
  const auto n = abs_errors.size();
  s.mean_abs = sum / static_cast<double>(n);
  s.rms = std::sqrt(sq / static_cast<double>(n));
  s.median_abs = n % 2 ? abs_errors[n / 2] : 0.5 * (abs_errors[n / 2 - 1] + abs_errors[n / 2]);
  // Nearest-rank percentile.
  const auto rank = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(n)));
  s.p95_abs = abs_errors[std::clamp<std::size_t>(rank, 1, n) - 1];
  return s;
}

// Required fields of annotations.json: a missing one or one of the wrong type is an error naming
// the file, the entry and what was expected; nothing is defaulted.
struct Fields {
  std::string file;
  [[noreturn]] void fail(const std::string& where, const std::string& message) const {
    throw std::runtime_error(file + ": " + (where.empty() ? "" : where + ": ") + message);
  }
  const nlohmann::json& get(const nlohmann::json& j, const char* key, const std::string& where, const char* expected) const {
    if (!j.is_object()) fail(where, std::string("expected an object holding '") + key + "'");
    const auto it = j.find(key);
    if (it == j.end()) fail(where, std::string("missing '") + key + "' (expected " + expected + ")");
    return *it;
  }
  double number(const nlohmann::json& j, const char* key, const std::string& where, const char* expected) const {
    const auto& v = get(j, key, where, expected);
    if (!v.is_number()) fail(where, std::string("'") + key + "' is " + v.dump() + " (expected " + expected + ")");
    return v.get<double>();
  }
  int integer(const nlohmann::json& j, const char* key, const std::string& where, const char* expected) const {
    const auto& v = get(j, key, where, expected);
    if (!v.is_number_integer()) fail(where, std::string("'") + key + "' is " + v.dump() + " (expected " + expected + ")");
    return v.get<int>();
  }
  bool boolean(const nlohmann::json& j, const char* key, const std::string& where, const char* expected) const {
    const auto& v = get(j, key, where, expected);
    if (!v.is_boolean()) fail(where, std::string("'") + key + "' is " + v.dump() + " (expected " + expected + ")");
    return v.get<bool>();
  }
  std::string string(const nlohmann::json& j, const char* key, const std::string& where, const char* expected) const {
    const auto& v = get(j, key, where, expected);
    if (!v.is_string()) fail(where, std::string("'") + key + "' is " + v.dump() + " (expected " + expected + ")");
    return v.get<std::string>();
  }
  std::vector<double> numbers(const nlohmann::json& j, const char* key, std::size_t n, const std::string& where,
                              const char* expected) const {
    const auto& v = get(j, key, where, expected);
    bool ok = v.is_array() && v.size() == n;
    for (std::size_t i = 0; ok && i < n; ++i) ok = v[i].is_number();
    if (!ok) fail(where, std::string("'") + key + "' is " + v.dump() + " (expected " + expected + ")");
    std::vector<double> out;
    for (const auto& x : v) out.push_back(x.get<double>());
    return out;
  }
  const nlohmann::json& array(const nlohmann::json& j, const char* key, const char* expected) const {
    const auto& v = get(j, key, "", expected);
    if (!v.is_array()) fail("", std::string("'") + key + "' is not an array (expected " + expected + ")");
    return v;
  }
};

}  // namespace

Detector builtin_detector(std::shared_ptr<const DoorDetector> detector, const CameraModel& camera) {
  return [detector = std::move(detector), camera](const Image& image) {
    const Findings f = detector->detect(image);
    const double w = image.width, h = image.height, focal = 0.5 * w / std::tan(0.5 * camera.intrinsics.horizontal_fov);
    std::vector<Detection> out;
    for (const DoorSighting& s : f.doors) {
      Detection d;
      d.room = s.room;
      d.bearing = s.bearing;
      d.box = Box{s.left * w, (s.bottom - s.height) * h, s.right * w, s.bottom * h};
      // Ground plane: the row of the blob's lower edge, below the horizon, at the camera's height.
      const double v = s.bottom * h;
      if (v < h - 0.5) {
        const double depression = std::atan((v - 0.5 * h) / focal) - camera.pitch;
        if (depression > 0.01) d.distance = camera.height / std::tan(depression);
      }
      out.push_back(d);
    }
    for (const ClosedDoorSighting& s : f.closed) {
      Detection d;
      d.closed = true;
      d.bearing = s.bearing;
      out.push_back(d);
    }
    return out;
  };
}

world::OfficeModel Dataset::detector_office() const {
  world::OfficeModel model;
  model.name = office;
  for (const auto& c : categories) {
    if (c.closed) continue;
    world::Room room;
    room.id = c.room;
    room.name = c.name;
    room.colour = c.colour;
    model.rooms.push_back(room);
  }
  return model;
}

const Category* Dataset::category(int id) const {
  for (const auto& c : categories)
    if (c.id == id) return &c;
  return nullptr;
}

Dataset load_dataset(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "annotations.json";
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot read (not an officebot frames dataset?)");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
  const Fields f{file.string()};
  Dataset d;
  d.dir = dir;
  const auto& info = f.get(j, "info", "", "the dataset's info object");
  const std::string format = f.string(info, "format", "info", "\"officebot-frames/2\"");
  if (format == "officebot-frames/1")
    f.fail("info", "format officebot-frames/1 predates door geometry and lighting in the annotations: write the "
                   "dataset again with officebot frames (expected officebot-frames/2)");
  if (format != "officebot-frames/2") f.fail("info", "format is '" + format + "' (expected officebot-frames/2)");
  d.office = f.string(info, "office", "info", "the office's name");

  const auto& light = f.get(j, "lighting", "", "the lighting the frames were rendered under");
  d.lighting.preset = f.string(light, "preset", "lighting", "a lighting preset's name");
  const auto bg = f.numbers(light, "background", 3, "lighting", "[r, g, b] in [0, 1]");
  d.lighting.background = {static_cast<float>(bg[0]), static_cast<float>(bg[1]), static_cast<float>(bg[2])};

  const auto& cam = f.get(j, "camera", "", "the camera's intrinsics and mount");
  d.camera.intrinsics.width = f.integer(cam, "width", "camera", "pixels, an integer");
  d.camera.intrinsics.height = f.integer(cam, "height", "camera", "pixels, an integer");
  d.camera.intrinsics.horizontal_fov = f.number(cam, "horizontal_fov_deg", "camera", "degrees") / kDeg;
  d.camera.intrinsics.near_clip = f.number(cam, "near_m", "camera", "metres");
  d.camera.intrinsics.far_clip = f.number(cam, "far_m", "camera", "metres");
  if (d.camera.intrinsics.width <= 0 || d.camera.intrinsics.height <= 0)
    f.fail("camera", "width and height must be positive");
  const auto& mount = f.get(cam, "mount", "camera", "the camera's mount: position_m and pitch_deg");
  d.camera.height = f.numbers(mount, "position_m", 3, "camera.mount", "[x, y, z] in metres")[2];
  d.camera.pitch = f.number(mount, "pitch_deg", "camera.mount", "degrees, positive up") / kDeg;

  for (const auto& l : f.array(j, "levels", "the camera-effect levels")) {
    d.levels.push_back({f.string(l, "name", "levels[" + std::to_string(d.levels.size()) + "]", "the level's name"),
                        f.string(l, "spec", "levels[" + std::to_string(d.levels.size()) + "]", "the level's effects")});
  }
  for (const auto& c : f.array(j, "categories", "the door categories")) {
    const std::string where = "categories[" + std::to_string(d.categories.size()) + "]";
    Category k;
    k.id = f.integer(c, "id", where, "an integer");
    k.name = f.string(c, "name", where, "a name");
    k.room = f.integer(c, "room", where, "a room id (0 for the closed category)");
    k.closed = f.boolean(c, "closed", where, "true or false");
    const auto rgb = f.numbers(c, "colour", 3, where, "[r, g, b] in [0, 1]");
    k.colour = {static_cast<float>(rgb[0]), static_cast<float>(rgb[1]), static_cast<float>(rgb[2])};
    d.categories.push_back(k);
  }
  std::vector<std::size_t> index_of_id;
  for (const auto& im : f.array(j, "images", "the images")) {
    const std::string where = "images[" + std::to_string(d.images.size()) + "]";
    ImageTruth t;
    t.id = f.integer(im, "id", where, "a positive integer");
    t.file = f.string(im, "file_name", where, "a file relative to the dataset");
    t.level = f.string(im, "level", where, "a camera-effect level's name");
    if (t.id <= 0) f.fail(where, "image id " + std::to_string(t.id) + " is not positive");
    if (index_of_id.size() <= static_cast<std::size_t>(t.id)) index_of_id.resize(static_cast<std::size_t>(t.id) + 1, SIZE_MAX);
    index_of_id[static_cast<std::size_t>(t.id)] = d.images.size();
    d.images.push_back(std::move(t));
  }
  std::size_t count = 0;
  for (const auto& a : f.array(j, "annotations", "the doors in view")) {
    std::string where = "annotations[" + std::to_string(count++) + "]";
    TruthDoor t;
    t.id = f.integer(a, "id", where, "an integer");
    where = "annotation " + std::to_string(t.id);
    const int image_id = f.integer(a, "image_id", where, "an image's id");
    if (image_id <= 0 || static_cast<std::size_t>(image_id) >= index_of_id.size() ||
        index_of_id[static_cast<std::size_t>(image_id)] == SIZE_MAX)
      f.fail(where, "names no image (image_id " + std::to_string(image_id) + ")");
    t.category = f.integer(a, "category_id", where, "a category's id");
    t.door = f.integer(a, "door", where, "the door's index in the office");
    t.room = f.integer(a, "room", where, "the door's room id");
    t.open = f.boolean(a, "open", where, "true or false");
    const auto b = f.numbers(a, "bbox", 4, where, "[x, y, width, height] in pixels");
    t.box = {b[0], b[1], b[0] + b[2], b[1] + b[3]};
    t.pixels = f.integer(a, "pixels", where, "visible pixels, an integer");
    t.visible_fraction = f.number(a, "visible_fraction", where, "a share in [0, 1]");
    t.truncation = f.number(a, "truncation", where, "a share in [0, 1]");
    t.distance = f.number(a, "distance_m", where, "metres, horizontal, camera to doorway centre");
    t.bearing = f.number(a, "bearing_rad", where, "radians from the optical axis, positive left");
    t.viewing_angle = f.number(a, "viewing_angle_rad", where, "radians from the door's normal, [0, pi/2]");
    const auto pos = f.numbers(a, "door_position_m", 3, where, "the doorway's centre [x, y, z] in metres");
    const auto nrm = f.numbers(a, "door_normal", 3, where, "the door's unit normal [x, y, z], into the room");
    t.position = {pos[0], pos[1], pos[2]};
    t.normal = {nrm[0], nrm[1], nrm[2]};
    t.frame_height = f.number(a, "frame_height_m", where, "the door frame's height in metres");
    d.images[index_of_id[static_cast<std::size_t>(image_id)]].doors.push_back(t);
  }
  return d;
}

Image load_image(const Dataset& dataset, const ImageTruth& image) {
  const std::filesystem::path path = dataset.dir / image.file;
  const cv::Mat bgr = cv::imread(path.string(), cv::IMREAD_COLOR);
  if (bgr.empty()) throw std::runtime_error(path.string() + ": cannot read");
  Image out(bgr.cols, bgr.rows);
  cv::Mat rgb(bgr.rows, bgr.cols, CV_8UC3, out.rgb.data());
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return out;
}

int category_of(const Dataset& dataset, const Detection& detection) {
  for (const auto& c : dataset.categories) {
    if (detection.closed ? c.closed : (!c.closed && c.room == detection.room)) return c.id;
  }
  return 0;
}

FrameMatch match_frame(const Dataset& dataset, const ImageTruth& truth, const std::vector<Detection>& detections,
                       const EvalConfig& config) {
  const CameraModel& camera = dataset.camera;
  const double min_pixels = config.min_pixels_fraction * camera.intrinsics.width * camera.intrinsics.height;
  FrameMatch out;
  std::vector<int> det_category(detections.size());
  for (std::size_t i = 0; i < detections.size(); ++i) det_category[i] = category_of(dataset, detections[i]);
  std::vector<char> det_used(detections.size(), 0), truth_used(truth.doors.size(), 0);
  // Required doors first, then the optional (tiny) ones.
  for (int pass = 0; pass < 2; ++pass) {
    struct Candidate {
      double cost;
      int det, door;
      double error;
    };
    std::vector<Candidate> candidates;
    for (std::size_t t = 0; t < truth.doors.size(); ++t) {
      const TruthDoor& door = truth.doors[t];
      const bool required = door.pixels >= min_pixels;
      if (required != (pass == 0)) continue;
      for (std::size_t i = 0; i < detections.size(); ++i) {
        if (det_category[i] != door.category) continue;
        const double u = column_of(detections[i], camera);
        if (u < door.box.x0 - config.column_margin || u > door.box.x1 + config.column_margin) continue;
        const double error = wrap(detections[i].bearing - door.bearing);
        candidates.push_back({std::fabs(error), static_cast<int>(i), static_cast<int>(t), error});
      }
    }
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
      if (a.cost != b.cost) return a.cost < b.cost;
      if (a.det != b.det) return a.det < b.det;
      return a.door < b.door;
    });
    for (const auto& c : candidates) {
      if (det_used[static_cast<std::size_t>(c.det)] || truth_used[static_cast<std::size_t>(c.door)]) continue;
      det_used[static_cast<std::size_t>(c.det)] = 1;
      truth_used[static_cast<std::size_t>(c.door)] = 1;
      if (pass == 0)
        out.matched.push_back({c.det, c.door, c.error});
      else
        out.optional_found.push_back(c.det);
    }
  }
  for (std::size_t i = 0; i < detections.size(); ++i)
    if (!det_used[i]) out.false_positives.push_back(static_cast<int>(i));
  for (std::size_t t = 0; t < truth.doors.size(); ++t)
    if (!truth_used[t] && truth.doors[t].pixels >= min_pixels) out.missed.push_back(static_cast<int>(t));
  std::sort(out.matched.begin(), out.matched.end(), [](const auto& a, const auto& b) { return a.detection < b.detection; });
  std::sort(out.optional_found.begin(), out.optional_found.end());
  return out;
}

Evaluation evaluate(const Dataset& dataset, const std::vector<std::vector<Detection>>& detections,
                    const EvalConfig& config, const std::string& detector_name) {
  if (detections.size() != dataset.images.size())
    throw std::invalid_argument("evaluate: " + std::to_string(detections.size()) + " detection lists for " +
                                std::to_string(dataset.images.size()) + " images");
  const std::size_t nd = config.distance_edges.size() > 1 ? config.distance_edges.size() - 1 : 0;
  const std::size_t na = config.angle_edges_deg.size() > 1 ? config.angle_edges_deg.size() - 1 : 0;
  std::vector<double> angle_edges;
  for (double a : config.angle_edges_deg) angle_edges.push_back(a / kDeg);

  auto fresh = [&](const Category& c) {
    CategoryResult r;
    r.category = c;
    r.by_distance.assign(nd, {});
    r.by_angle.assign(na, {});
    return r;
  };
  Evaluation ev;
  ev.detector = detector_name;
  ev.config = config;
  std::vector<std::string> level_names;
  for (const auto& l : dataset.levels) level_names.push_back(l.name);
  for (const auto& im : dataset.images)
    if (std::find(level_names.begin(), level_names.end(), im.level) == level_names.end()) level_names.push_back(im.level);
  struct Errors {
    std::vector<std::vector<double>> per_category, whole_per_category;
    std::vector<double> open, whole_open;
  };
  std::vector<Errors> errors(level_names.size());
  for (std::size_t l = 0; l < level_names.size(); ++l) {
    LevelResult lr;
    lr.level.name = level_names[l];
    for (const auto& lv : dataset.levels)
      if (lv.name == level_names[l]) lr.level.effects = lv.effects;
    for (const auto& c : dataset.categories) lr.categories.push_back(fresh(c));
    lr.open_doors = fresh(Category{0, "open doors (all colours)", 0, false, {}});
    lr.closed_doors = fresh(Category{0, "closed doors", 0, true, {}});
    errors[l].per_category.resize(dataset.categories.size());
    errors[l].whole_per_category.resize(dataset.categories.size());
    ev.levels.push_back(std::move(lr));
  }
  auto category_index = [&](int id) -> int {
    for (std::size_t i = 0; i < dataset.categories.size(); ++i)
      if (dataset.categories[i].id == id) return static_cast<int>(i);
    return -1;
  };
  for (std::size_t i = 0; i < dataset.images.size(); ++i) {
    const ImageTruth& im = dataset.images[i];
    const auto l = static_cast<std::size_t>(std::find(level_names.begin(), level_names.end(), im.level) - level_names.begin());
    LevelResult& lr = ev.levels[l];
    ++lr.images;
    const FrameMatch m = match_frame(dataset, im, detections[i], config);
    // Adds one outcome to a category, its level's open/closed summary, and their bins.
    auto add = [&](int category_id, double distance, double angle, long Counts::*field) {
      const int k = category_index(category_id);
      std::vector<CategoryResult*> targets;
      if (k >= 0) {
        targets.push_back(&lr.categories[static_cast<std::size_t>(k)]);
        targets.push_back(dataset.categories[static_cast<std::size_t>(k)].closed ? &lr.closed_doors : &lr.open_doors);
      }
      for (CategoryResult* r : targets) {
        ++(r->all.*field);
        if (const int b = bin_of(config.distance_edges, distance); b >= 0) ++(r->by_distance[static_cast<std::size_t>(b)].*field);
        if (const int b = bin_of(angle_edges, angle); b >= 0) ++(r->by_angle[static_cast<std::size_t>(b)].*field);
      }
    };
    for (const auto& p : m.matched) {
      const TruthDoor& t = im.doors[static_cast<std::size_t>(p.truth)];
      add(t.category, t.distance, t.viewing_angle, &Counts::tp);
      const int k = category_index(t.category);
      if (k >= 0) {
        const auto ku = static_cast<std::size_t>(k);
        const bool whole = t.truncation <= config.whole_truncation, open = !dataset.categories[ku].closed;
        errors[l].per_category[ku].push_back(std::fabs(p.bearing_error));
        if (whole) errors[l].whole_per_category[ku].push_back(std::fabs(p.bearing_error));
        if (open) errors[l].open.push_back(std::fabs(p.bearing_error));
        if (open && whole) errors[l].whole_open.push_back(std::fabs(p.bearing_error));
      }
    }
    for (int t : m.missed) {
      const TruthDoor& door = im.doors[static_cast<std::size_t>(t)];
      add(door.category, door.distance, door.viewing_angle, &Counts::fn);
    }
    for (int d : m.false_positives) {
      const Detection& det = detections[i][static_cast<std::size_t>(d)];
      add(category_of(dataset, det), det.distance, std::nan(""), &Counts::fp);
    }
  }
  for (std::size_t l = 0; l < ev.levels.size(); ++l) {
    LevelResult& lr = ev.levels[l];
    std::vector<double> closed, closed_whole;
    for (std::size_t k = 0; k < lr.categories.size(); ++k) {
      lr.categories[k].bearing = stats_of(errors[l].per_category[k]);
      lr.categories[k].bearing_whole = stats_of(errors[l].whole_per_category[k]);
      if (lr.categories[k].category.closed) {
        closed.insert(closed.end(), errors[l].per_category[k].begin(), errors[l].per_category[k].end());
        closed_whole.insert(closed_whole.end(), errors[l].whole_per_category[k].begin(), errors[l].whole_per_category[k].end());
      }
    }
    lr.open_doors.bearing = stats_of(errors[l].open);
    lr.open_doors.bearing_whole = stats_of(errors[l].whole_open);
    lr.closed_doors.bearing = stats_of(closed);
    lr.closed_doors.bearing_whole = stats_of(closed_whole);
  }
  return ev;
}

Evaluation evaluate_dataset(const Dataset& dataset, const Detector& detector, const EvalConfig& config,
                            const std::string& detector_name) {
  std::vector<std::vector<Detection>> detections;
  detections.reserve(dataset.images.size());
  for (const auto& im : dataset.images) detections.push_back(detector(load_image(dataset, im)));
  return evaluate(dataset, detections, config, detector_name);
}

namespace {

nlohmann::ordered_json ratio(double v) { return std::isfinite(v) ? nlohmann::ordered_json(std::round(v * 1e6) / 1e6) : nlohmann::ordered_json(); }

nlohmann::ordered_json counts_json(const Counts& c) {
  return {{"tp", c.tp}, {"fp", c.fp}, {"fn", c.fn}, {"precision", ratio(c.precision())}, {"recall", ratio(c.recall())}};
}

nlohmann::ordered_json errors_json(const ErrorStats& s) {
  auto deg = [](double v) { return std::isfinite(v) ? nlohmann::ordered_json(std::round(v * kDeg * 1e4) / 1e4) : nlohmann::ordered_json(); };
  return {{"n", s.n}, {"mean_abs", deg(s.mean_abs)}, {"median_abs", deg(s.median_abs)}, {"rms", deg(s.rms)}, {"p95_abs", deg(s.p95_abs)}};
}

nlohmann::ordered_json category_json(const CategoryResult& r, const EvalConfig& config) {
  nlohmann::ordered_json j;
  if (r.category.id != 0) j["id"] = r.category.id;
  j["name"] = r.category.name;
  if (!r.category.closed && r.category.room != 0) j["room"] = r.category.room;
  j["closed"] = r.category.closed;
  const nlohmann::ordered_json all = counts_json(r.all);
  for (const auto& [k, v] : all.items()) j[k] = v;
  j["bearing_error_deg"] = errors_json(r.bearing);
  j["bearing_error_whole_deg"] = errors_json(r.bearing_whole);
  auto& bd = j["by_distance"] = nlohmann::ordered_json::array();
  for (std::size_t b = 0; b < r.by_distance.size(); ++b) {
    nlohmann::ordered_json e = {{"from_m", config.distance_edges[b]}, {"to_m", config.distance_edges[b + 1]}};
    const nlohmann::ordered_json c = counts_json(r.by_distance[b]);
    for (const auto& [k, v] : c.items()) e[k] = v;
    bd.push_back(e);
  }
  auto& ba = j["by_viewing_angle"] = nlohmann::ordered_json::array();
  for (std::size_t b = 0; b < r.by_angle.size(); ++b) {
    nlohmann::ordered_json e = {{"from_deg", config.angle_edges_deg[b]}, {"to_deg", config.angle_edges_deg[b + 1]}};
    const nlohmann::ordered_json c = counts_json(r.by_angle[b]);
    for (const auto& [k, v] : c.items()) e[k] = v;
    ba.push_back(e);
  }
  return j;
}

std::string fmt(double v, const char* f = "%.3f") {
  if (!std::isfinite(v)) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace


namespace {

double r6(double v) { return std::round(v * 1e6) / 1e6; }
nlohmann::ordered_json deg_or_null(double rad) {
  return std::isfinite(rad) ? nlohmann::ordered_json(std::round(rad * kDeg * 1e4) / 1e4) : nlohmann::ordered_json();
}
nlohmann::ordered_json num_or_null(double v) { return std::isfinite(v) ? nlohmann::ordered_json(r6(v)) : nlohmann::ordered_json(); }

nlohmann::ordered_json truth_json(const Dataset& dataset, const TruthDoor& t) {
  const Category* c = dataset.category(t.category);
  nlohmann::ordered_json j;
  j["annotation_id"] = t.id;
  j["category_id"] = t.category;
  j["category"] = c ? c->name : "";
  j["door"] = t.door;
  j["room"] = t.room;
  j["open"] = t.open;
  j["box"] = {r6(t.box.x0), r6(t.box.y0), r6(t.box.x1), r6(t.box.y1)};
  j["pixels"] = t.pixels;
  j["truncation"] = r6(t.truncation);
  j["distance_m"] = num_or_null(t.distance);
  j["bearing_deg"] = deg_or_null(t.bearing);
  j["viewing_angle_deg"] = deg_or_null(t.viewing_angle);
  j["door_position_m"] = {r6(t.position.x()), r6(t.position.y()), r6(t.position.z())};
  j["door_normal"] = {r6(t.normal.x()), r6(t.normal.y()), r6(t.normal.z())};
  return j;
}

// Per image: how bad it is (misses + false positives, then the largest |bearing error|).
struct FrameScore {
  std::size_t image = 0;
  int errors = 0;
  double worst_bearing = 0;
};

}  // namespace

std::string detections_jsonl(const Dataset& dataset, const std::vector<std::vector<Detection>>& detections,
                             const EvalConfig& config) {
  if (detections.size() != dataset.images.size())
    throw std::invalid_argument("detections_jsonl: " + std::to_string(detections.size()) + " detection lists for " +
                                std::to_string(dataset.images.size()) + " images");
  std::ostringstream out;
  for (std::size_t i = 0; i < dataset.images.size(); ++i) {
    const ImageTruth& im = dataset.images[i];
    const std::vector<Detection>& dets = detections[i];
    const FrameMatch m = match_frame(dataset, im, dets, config);
    std::vector<int> truth_of(dets.size(), -1);
    std::vector<double> error_of(dets.size(), std::nan(""));
    std::vector<std::string> outcome(dets.size(), "fp");
    for (const auto& p : m.matched) {
      truth_of[static_cast<std::size_t>(p.detection)] = p.truth;
      error_of[static_cast<std::size_t>(p.detection)] = p.bearing_error;
      outcome[static_cast<std::size_t>(p.detection)] = "tp";
    }
    for (int d : m.optional_found) outcome[static_cast<std::size_t>(d)] = "optional";
    for (std::size_t k = 0; k < dets.size(); ++k) {
      const Detection& det = dets[k];
      nlohmann::ordered_json row;
      row["row"] = "detection";
      row["image_id"] = im.id;
      row["file"] = im.file;
      row["level"] = im.level;
      row["detection"] = k;
      row["class"] = det.closed ? "closed" : "open";
      row["room"] = det.closed ? nlohmann::ordered_json() : nlohmann::ordered_json(det.room);
      const int category = category_of(dataset, det);
      row["category_id"] = category;
      const Category* c = dataset.category(category);
      row["category"] = c ? c->name : "";
      row["box"] = det.box ? nlohmann::ordered_json{r6(det.box->x0), r6(det.box->y0), r6(det.box->x1), r6(det.box->y1)}
                           : nlohmann::ordered_json();
      row["bearing_deg"] = deg_or_null(det.bearing);
      row["distance_m"] = num_or_null(det.distance);
      row["outcome"] = outcome[k];
      row["truth"] = truth_of[k] >= 0 ? truth_json(dataset, im.doors[static_cast<std::size_t>(truth_of[k])]) : nlohmann::ordered_json();
      row["bearing_error_deg"] = deg_or_null(error_of[k]);
      out << row.dump() << "\n";
    }
    for (int t : m.missed) {
      nlohmann::ordered_json row;
      row["row"] = "missed";
      row["image_id"] = im.id;
      row["file"] = im.file;
      row["level"] = im.level;
      row["outcome"] = "fn";
      row["truth"] = truth_json(dataset, im.doors[static_cast<std::size_t>(t)]);
      out << row.dump() << "\n";
    }
  }
  return out.str();
}

int write_contact_sheet(const Dataset& dataset, const std::vector<std::vector<Detection>>& detections,
                        const EvalConfig& config, const std::filesystem::path& png, int max_frames, int scale) {
  if (detections.size() != dataset.images.size())
    throw std::invalid_argument("write_contact_sheet: " + std::to_string(detections.size()) + " detection lists for " +
                                std::to_string(dataset.images.size()) + " images");
  scale = std::max(scale, 1);
  std::vector<FrameScore> scores;
  std::vector<FrameMatch> matches;
  for (std::size_t i = 0; i < dataset.images.size(); ++i) {
    matches.push_back(match_frame(dataset, dataset.images[i], detections[i], config));
    const FrameMatch& m = matches.back();
    FrameScore s{i, static_cast<int>(m.missed.size() + m.false_positives.size()), 0.0};
    for (const auto& p : m.matched) s.worst_bearing = std::max(s.worst_bearing, std::fabs(p.bearing_error));
    if (s.errors > 0) scores.push_back(s);
  }
  // Worst first; equal ones in dataset order.
  std::stable_sort(scores.begin(), scores.end(), [](const FrameScore& a, const FrameScore& b) {
    if (a.errors != b.errors) return a.errors > b.errors;
    return a.worst_bearing > b.worst_bearing;
  });
  if (static_cast<int>(scores.size()) > max_frames) scores.resize(static_cast<std::size_t>(std::max(max_frames, 0)));
  const int w = dataset.camera.intrinsics.width * scale, h = dataset.camera.intrinsics.height * scale;
  constexpr int kCaption = 34, kColumns = 4;
  const int n = static_cast<int>(scores.size());
  const int columns = std::clamp(n, 1, kColumns), rows = std::max(1, (n + kColumns - 1) / kColumns);
  cv::Mat sheet(rows * (h + kCaption), columns * w, CV_8UC3, cv::Scalar(40, 40, 40));
  if (n == 0)
    cv::putText(sheet, "no errors", {8, h / 2}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  const auto rect = [&](const Box& b) {
    return cv::Rect(cv::Point(static_cast<int>(std::lround(b.x0 * scale)), static_cast<int>(std::lround(b.y0 * scale))),
                    cv::Point(static_cast<int>(std::lround(b.x1 * scale)) - 1, static_cast<int>(std::lround(b.y1 * scale)) - 1));
  };
  // BGR.
  const cv::Scalar green(60, 220, 60), red(40, 40, 255), yellow(0, 230, 255), magenta(255, 60, 255);
  for (int k = 0; k < n; ++k) {
    const std::size_t i = scores[static_cast<std::size_t>(k)].image;
    const ImageTruth& im = dataset.images[i];
    const FrameMatch& m = matches[i];
    const Image image = load_image(dataset, im);
    cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
    cv::Mat tile;
    cv::cvtColor(rgb, tile, cv::COLOR_RGB2BGR);
    cv::resize(tile, tile, cv::Size(w, h), 0, 0, cv::INTER_NEAREST);
    std::vector<char> found(im.doors.size(), 1);
    for (int t : m.missed) found[static_cast<std::size_t>(t)] = 0;
    for (std::size_t t = 0; t < im.doors.size(); ++t) {
      const bool required = std::find(m.missed.begin(), m.missed.end(), static_cast<int>(t)) != m.missed.end() ||
                            std::any_of(m.matched.begin(), m.matched.end(), [&](const auto& p) { return p.truth == static_cast<int>(t); });
      if (!required) continue;  // optional (tiny) doors are not drawn
      cv::rectangle(tile, rect(im.doors[t].box), found[t] ? green : red, 1);
    }
    const auto& dets = detections[i];
    for (std::size_t d = 0; d < dets.size(); ++d) {
      const bool fp = std::find(m.false_positives.begin(), m.false_positives.end(), static_cast<int>(d)) != m.false_positives.end();
      const cv::Scalar colour = fp ? magenta : yellow;
      if (dets[d].box) {
        cv::Rect r = rect(*dets[d].box);
        r.x += 1, r.y += 1, r.width = std::max(1, r.width - 2), r.height = std::max(1, r.height - 2);
        cv::rectangle(tile, r, colour, 1);
      } else {
        const double u = 0.5 * dataset.camera.intrinsics.width - dataset.camera.focal() * std::tan(dets[d].bearing);
        const int x = static_cast<int>(std::lround(u * scale));
        cv::line(tile, {x, 0}, {x, h - 1}, colour, 1);
        cv::putText(tile, dets[d].closed ? "closed" : "open", {x + 3, 14}, cv::FONT_HERSHEY_PLAIN, 0.9, colour, 1);
      }
    }
    const int x0 = (k % kColumns) * w, y0 = (k / kColumns) * (h + kCaption);
    tile.copyTo(sheet(cv::Rect(x0, y0, w, h)));
    char line1[160], line2[160];
    std::snprintf(line1, sizeof line1, "#%d %s", im.id, std::filesystem::path(im.file).filename().string().c_str());
    std::snprintf(line2, sizeof line2, "miss %zu false %zu found %zu  %.1f deg", m.missed.size(), m.false_positives.size(),
                  m.matched.size(), scores[static_cast<std::size_t>(k)].worst_bearing * kDeg);
    cv::putText(sheet, line1, {x0 + 4, y0 + h + 14}, cv::FONT_HERSHEY_PLAIN, 0.9, cv::Scalar(255, 255, 255), 1);
    cv::putText(sheet, line2, {x0 + 4, y0 + h + 28}, cv::FONT_HERSHEY_PLAIN, 0.9, cv::Scalar(200, 200, 200), 1);
  }
  if (!png.parent_path().empty()) std::filesystem::create_directories(png.parent_path());
  if (!cv::imwrite(png.string(), sheet)) throw std::runtime_error(png.string() + ": cannot write");
  return n;
}

std::string to_json(const Evaluation& ev, const Dataset& dataset) {
  nlohmann::ordered_json j;
  j["format"] = "officebot-perception/1";
  j["dataset"] = dataset.dir.filename().empty() ? dataset.dir.parent_path().filename().string() : dataset.dir.filename().string();
  j["office"] = dataset.office;
  j["lighting"] = {{"preset", dataset.lighting.preset},
                   {"background", {r6(dataset.lighting.background.r), r6(dataset.lighting.background.g), r6(dataset.lighting.background.b)}}};
  j["detector"] = ev.detector;
  j["images"] = dataset.images.size();
  j["config"] = {{"min_pixels_fraction", ev.config.min_pixels_fraction},
                 {"column_margin_px", ev.config.column_margin},
                 {"whole_truncation", ev.config.whole_truncation},
                 {"distance_edges_m", ev.config.distance_edges},
                 {"viewing_angle_edges_deg", ev.config.angle_edges_deg}};
  auto& levels = j["levels"] = nlohmann::ordered_json::array();
  for (const auto& lr : ev.levels) {
    nlohmann::ordered_json l;
    l["name"] = lr.level.name;
    l["effects"] = lr.level.effects;
    l["images"] = lr.images;
    l["open_doors"] = category_json(lr.open_doors, ev.config);
    l["closed_doors"] = category_json(lr.closed_doors, ev.config);
    l["closed_door_detection_rate"] = ratio(lr.closed_doors.all.recall());
    auto& cats = l["categories"] = nlohmann::ordered_json::array();
    for (const auto& c : lr.categories) cats.push_back(category_json(c, ev.config));
    levels.push_back(std::move(l));
  }
  return j.dump(1) + "\n";
}

std::string report_markdown(const Evaluation& ev, const Dataset& dataset, const std::vector<std::string>& figures) {
  std::ostringstream md;
  md << "## Door detection on rendered frames\n\n";
  md << "Detector `" << ev.detector << "` on " << dataset.images.size() << " images of " << dataset.office << " ("
     << dataset.camera.intrinsics.width << "x" << dataset.camera.intrinsics.height << ", lighting `"
     << dataset.lighting.preset << "`, "
     << fmt(dataset.camera.intrinsics.horizontal_fov * kDeg, "%.0f") << " degrees). A detection is a true positive when "
     << "its column falls inside a door of its colour's box (+-" << fmt(ev.config.column_margin, "%.0f")
     << " px); doors under " << fmt(ev.config.min_pixels_fraction * 100, "%.1f")
     << "% of the image are optional. Bearing errors are |detected - true| to the doorway's centre; "
        "'whole doors' counts only doors at most " << fmt(ev.config.whole_truncation * 100, "%.0f")
     << "% cut by the image edge (a cut door's blob is off its centre).\n\n";
  for (const auto& lr : ev.levels) {
    md << "### Level `" << lr.level.name << "` (" << lr.level.effects << "), " << lr.images << " images\n\n";
    md << "| category | TP | FP | FN | precision | recall | bearing error median (deg) | p95 (deg) | median, whole doors (deg) |\n";
    md << "|---|---|---|---|---|---|---|---|---|\n";
    auto row = [&](const CategoryResult& c) {
      md << "| " << c.category.name << " | " << c.all.tp << " | " << c.all.fp << " | " << c.all.fn << " | "
         << fmt(c.all.precision()) << " | " << fmt(c.all.recall()) << " | " << fmt(c.bearing.median_abs * kDeg, "%.2f")
         << " | " << fmt(c.bearing.p95_abs * kDeg, "%.2f") << " | " << fmt(c.bearing_whole.median_abs * kDeg, "%.2f")
         << " |\n";
    };
    for (const auto& c : lr.categories) row(c);
    row(lr.open_doors);
    md << "\nClosed-door detection rate: " << fmt(lr.closed_doors.all.recall()) << " (" << lr.closed_doors.all.tp << " of "
       << lr.closed_doors.all.tp + lr.closed_doors.all.fn << ").\n\n";
  }
  for (const auto& f : figures) md << "![" << std::filesystem::path(f).stem().string() << "](" << f << ")\n";
  if (!figures.empty()) md << "\n";
  return md.str();
}

}  // namespace officebot::perception::eval
