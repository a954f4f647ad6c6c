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

template <class J>
const J& need(const J& j, const char* key, const std::string& file) {
  if (!j.contains(key)) throw std::runtime_error(file + ": missing '" + key + "'");
  return j.at(key);
}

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
  const std::string name = file.string();
  Dataset d;
  d.dir = dir;
  try {
    const auto& info = need(j, "info", name);
    if (need(info, "format", name).get<std::string>().rfind("officebot-frames/1", 0) != 0)
      throw std::runtime_error(name + ": format is not officebot-frames/1");
    d.office = info.value("office", "");
    const auto& cam = need(j, "camera", name);
    d.camera.intrinsics.width = need(cam, "width", name).get<int>();
    d.camera.intrinsics.height = need(cam, "height", name).get<int>();
    d.camera.intrinsics.horizontal_fov = need(cam, "horizontal_fov_deg", name).get<double>() / kDeg;
    d.camera.intrinsics.near_clip = cam.value("near_m", 0.005);
    d.camera.intrinsics.far_clip = cam.value("far_m", 5.0);
    if (cam.contains("mount")) {
      d.camera.height = cam["mount"].at("position_m").at(2).get<double>();
      d.camera.pitch = cam["mount"].at("pitch_deg").get<double>() / kDeg;
    }
    for (const auto& l : need(j, "levels", name)) d.levels.push_back({l.at("name").get<std::string>(), l.value("spec", "none")});
    for (const auto& c : need(j, "categories", name)) {
      Category k;
      k.id = c.at("id").get<int>();
      k.name = c.at("name").get<std::string>();
      k.room = c.value("room", 0);
      k.closed = c.value("closed", false);
      const auto& rgb = c.at("colour");
      k.colour = {rgb.at(0).get<float>(), rgb.at(1).get<float>(), rgb.at(2).get<float>()};
      d.categories.push_back(k);
    }
    std::vector<std::size_t> index_of_id;
    for (const auto& im : need(j, "images", name)) {
      ImageTruth t;
      t.id = im.at("id").get<int>();
      t.file = im.at("file_name").get<std::string>();
      t.level = im.value("level", "");
      if (t.id <= 0) throw std::runtime_error(name + ": image id " + std::to_string(t.id) + " is not positive");
      if (index_of_id.size() <= static_cast<std::size_t>(t.id)) index_of_id.resize(static_cast<std::size_t>(t.id) + 1, SIZE_MAX);
      index_of_id[static_cast<std::size_t>(t.id)] = d.images.size();
      d.images.push_back(std::move(t));
    }
    for (const auto& a : need(j, "annotations", name)) {
      const int image_id = a.at("image_id").get<int>();
      if (image_id <= 0 || static_cast<std::size_t>(image_id) >= index_of_id.size() ||
          index_of_id[static_cast<std::size_t>(image_id)] == SIZE_MAX)
        throw std::runtime_error(name + ": annotation " + a.value("id", nlohmann::json()).dump() + " names no image");
      TruthDoor t;
      t.category = a.at("category_id").get<int>();
      t.door = a.value("door", -1);
      t.room = a.value("room", 0);
      t.open = a.value("open", true);
      const auto& b = a.at("bbox");
      t.box = {b.at(0).get<double>(), b.at(1).get<double>(), b.at(0).get<double>() + b.at(2).get<double>(),
               b.at(1).get<double>() + b.at(3).get<double>()};
      t.pixels = a.value("pixels", a.value("area", 0));
      t.visible_fraction = a.value("visible_fraction", 1.0);
      t.truncation = a.value("truncation", 0.0);
      t.distance = a.value("distance_m", std::nan(""));
      t.bearing = a.value("bearing_rad", 0.0);
      t.viewing_angle = a.value("viewing_angle_rad", 0.0);
      d.images[index_of_id[static_cast<std::size_t>(image_id)]].doors.push_back(t);
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(name + ": " + e.what());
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

std::string to_json(const Evaluation& ev, const Dataset& dataset) {
  nlohmann::ordered_json j;
  j["format"] = "officebot-perception/1";
  j["dataset"] = dataset.dir.filename().empty() ? dataset.dir.parent_path().filename().string() : dataset.dir.filename().string();
  j["office"] = dataset.office;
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
     << dataset.camera.intrinsics.width << "x" << dataset.camera.intrinsics.height << ", "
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
