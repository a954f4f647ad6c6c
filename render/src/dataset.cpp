#include "officebot/render/dataset.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "officebot/core/rng.hpp"
#include "officebot/render/camera.hpp"
#include "officebot/render/ground_truth.hpp"
#include "officebot/render/lighting.hpp"
#include "officebot/render/png.hpp"
#include "officebot/world/floor.hpp"
#include "officebot/world/world.hpp"

namespace officebot::render {
namespace {

constexpr double kPi = std::numbers::pi;

// Numbers in annotations.json: geometry to 1 µm / 1 µrad, so files read well and diff cleanly.
double round6(double v) { return std::round(v * 1e6) / 1e6; }

std::string frame_name(int index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06d.png", index + 1);
  return buf;
}

// The floor as the office's floor nodes' triangles (world::FloorArea, the sampler start poses use).
world::FloorArea floor_area(const world::OfficeModel& office) {
  world::FloorArea floor = world::FloorArea::whole(office);
  if (floor.empty()) throw std::runtime_error("poses: the office has no floor nodes");
  return floor;
}

// Free floor at p: nothing (walls, closed doors, objects) within `clearance` at IR height, and
// nothing standing on the floor right there.
bool free_at(const world::World& world, const Eigen::Vector2d& p, double clearance) {
  const Eigen::Vector3d centre(p.x(), p.y(), 0.015);
  if (auto hit = world.ray(Eigen::Vector3d(p.x(), p.y(), 0.5), Eigen::Vector3d(p.x(), p.y(), -0.01));
      hit && hit->point.z() > 0.003)
    return false;
  for (int k = 0; k < 16; ++k) {
    const double a = 2 * kPi * k / 16;
    const Eigen::Vector3d to = centre + clearance * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    if (!world.clear_line(centre, to, world::kSensedGroups)) return false;
  }
  return true;
}

std::vector<bool> door_states(const world::OfficeModel& office, const PoseSpec& spec, int index) {
  Rng rng = Rng(spec.seed).derive("doors").derive(static_cast<std::uint64_t>(index));
  std::vector<bool> open;
  for (std::size_t d = 0; d < office.doors.size(); ++d) open.push_back(!(rng.uniform() < spec.closed_probability));
  return open;
}

void set_doors(world::World& world, const std::vector<bool>& open) {
  for (std::size_t d = 0; d < open.size(); ++d)
    if (world.door_open(static_cast<int>(d)) != open[d]) world.set_door_open(static_cast<int>(d), open[d]);
}

bool valid_level_name(const std::string& name) {
  if (name.empty() || name.size() > 40) return false;
  return std::all_of(name.begin(), name.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_'; });
}

nlohmann::ordered_json effects_json(const CameraEffects& e) {
  nlohmann::ordered_json j;
  j["gaussian_sigma"] = e.gaussian_sigma;
  j["shot_gain"] = e.shot_gain;
  j["blur_sigma"] = e.blur_sigma;
  j["exposure"] = e.exposure;
  j["vignetting"] = e.vignetting;
  j["colour_cast"] = {e.colour_cast[0], e.colour_cast[1], e.colour_cast[2]};
  return j;
}

const char* model_name(ShadingModel m) { return m == ShadingModel::Pixel ? "pixel" : "vertex"; }

// What lit the frames: the preset's name, the background and every term (docs/perception-datasets.md).
nlohmann::ordered_json lighting_json(const Lighting& l) {
  auto f = [](float v) { return std::round(static_cast<double>(v) * 1e6) / 1e6; };
  nlohmann::ordered_json j;
  j["preset"] = l.preset;
  j["background"] = {f(l.background.r), f(l.background.g), f(l.background.b)};
  j["model"] = model_name(l.model);
  j["ambient"] = f(l.ambient);
  j["overhead"] = f(l.overhead);
  j["lamp_gain"] = f(l.lamp_gain);
  j["lamp_radius_m"] = f(l.lamp_radius);
  j["lamp_emission"] = f(l.lamp_emission);
  j["headlight"] = f(l.headlight);
  j["shadows"] = l.shadows;
  j["specular"] = f(l.specular);
  return j;
}

std::string colour_name(const world::Rgb& c) {
  double h = 0;
  const double mx = std::max({c.r, c.g, c.b}), mn = std::min({c.r, c.g, c.b}), d = mx - mn;
  if (d <= 0.05 || mx <= 0.1) return mx < 0.2 ? "black" : "grey";
  if (mx == c.r) h = 60.0 * std::fmod((c.g - c.b) / d + 6.0, 6.0);
  else if (mx == c.g) h = 60.0 * ((c.b - c.r) / d + 2.0);
  else h = 60.0 * ((c.r - c.g) / d + 4.0);
  static const std::pair<double, const char*> names[] = {{15, "red"},     {40, "orange"}, {70, "yellow"},
                                                         {160, "green"},  {200, "cyan"},  {260, "blue"},
                                                         {300, "purple"}, {340, "magenta"}, {361, "red"}};
  for (const auto& [limit, name] : names)
    if (h < limit) return name;
  return "red";
}

double hue_of(const world::Rgb& c) {
  const double mx = std::max({c.r, c.g, c.b}), mn = std::min({c.r, c.g, c.b}), d = mx - mn;
  if (d <= 0) return 0;
  if (mx == c.r) return 60.0 * std::fmod((c.g - c.b) / d + 6.0, 6.0);
  if (mx == c.g) return 60.0 * ((c.b - c.r) / d + 2.0);
  return 60.0 * ((c.r - c.g) / d + 4.0);
}

}  // namespace

void parse_pose_mode(const std::string& text, PoseSpec& spec) {
  if (text == "random") {
    spec.mode = PoseMode::Random;
  } else if (text == "grid") {
    spec.mode = PoseMode::Grid;
  } else if (text.rfind("trajectory:", 0) == 0 && text.size() > 11) {
    spec.mode = PoseMode::Trajectory;
    spec.trace = text.substr(11);
  } else {
    throw std::invalid_argument("--poses '" + text + "': expected random, grid or trajectory:TRACE.csv");
  }
}

std::vector<robot::Pose2> read_trace_poses(const std::filesystem::path& trace_csv) {
  std::ifstream in(trace_csv);
  if (!in) throw std::runtime_error(trace_csv.string() + ": cannot read");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(trace_csv.string() + ":1: empty trace");
  std::vector<std::string> header;
  {
    std::stringstream h(line);
    std::string col;
    while (std::getline(h, col, ',')) header.push_back(col);
  }
  auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::runtime_error(trace_csv.string() + ":1: no column '" + name + "'");
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t cx = column("x"), cy = column("y"), ct = column("theta");
  std::vector<robot::Pose2> poses;
  long number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream row(line);
    std::string cell;
    while (std::getline(row, cell, ',')) cells.push_back(cell);
    try {
      poses.push_back({std::stod(cells.at(cx)), std::stod(cells.at(cy)), std::stod(cells.at(ct))});
    } catch (const std::exception&) {
      throw std::runtime_error(trace_csv.string() + ":" + std::to_string(number) + ": expected numbers in x, y, theta");
    }
  }
  if (poses.empty()) throw std::runtime_error(trace_csv.string() + ": no rows");
  return poses;
}

std::vector<DatasetPose> make_poses(const world::OfficeModel& office, const PoseSpec& spec) {
  if (spec.count <= 0) throw std::invalid_argument("poses: count must be positive");
  if (!(spec.closed_probability >= 0 && spec.closed_probability <= 1))
    throw std::invalid_argument("poses: closed probability must be in [0, 1]");
  std::vector<DatasetPose> out;
  if (spec.mode == PoseMode::Trajectory) {
    const std::vector<robot::Pose2> trace = read_trace_poses(spec.trace);
    const std::size_t n = std::min(trace.size(), static_cast<std::size_t>(spec.count));
    for (std::size_t i = 0; i < n; ++i) {
      // Evenly spaced rows, first and last included.
      const std::size_t row = n == 1 ? 0 : i * (trace.size() - 1) / (n - 1);
      out.push_back({trace[row], door_states(office, spec, static_cast<int>(i))});
    }
    return out;
  }
  world::World world(office);
  const world::FloorArea floor = floor_area(office);
  if (spec.mode == PoseMode::Random) {
    for (int i = 0; i < spec.count; ++i) {
      DatasetPose pose{{}, door_states(office, spec, i)};
      set_doors(world, pose.door_open);
      Rng rng = Rng(spec.seed).derive("poses").derive(static_cast<std::uint64_t>(i));
      bool found = false;
      for (int attempt = 0; attempt < 10000 && !found; ++attempt) {
        // Uniform over the floor's triangles: never outside the building, whatever its shape.
        const Eigen::Vector2d p = floor.sample(rng);
        const double heading = rng.uniform(-kPi, kPi);
        if (!free_at(world, p, spec.clearance)) continue;
        pose.base = {p.x(), p.y(), heading};
        found = true;
      }
      if (!found) throw std::runtime_error("poses: no free floor found for frame " + std::to_string(i + 1));
      out.push_back(std::move(pose));
    }
    return out;
  }
  // Grid: all doors open for the free-space test, so that grids do not depend on door states.
  set_doors(world, std::vector<bool>(office.doors.size(), true));
  const Eigen::AlignedBox2d& all = floor.bounds();
  const double area = floor.area();
  constexpr int kHeadings = 8;
  double spacing = std::sqrt(area * kHeadings / spec.count);
  std::vector<Eigen::Vector2d> points;
  for (int round = 0; round < 60; ++round) {
    points.clear();
    for (double y = all.min().y() + 0.5 * spacing; y < all.max().y(); y += spacing)
      for (double x = all.min().x() + 0.5 * spacing; x < all.max().x(); x += spacing) {
        const Eigen::Vector2d p(x, y);
        if (floor.contains(p) && free_at(world, p, spec.clearance)) points.push_back(p);
      }
    if (static_cast<int>(points.size()) * kHeadings >= spec.count) break;
    spacing *= 0.85;
  }
  if (points.empty()) throw std::runtime_error("poses: no free floor on the grid");
  // Evenly spaced positions (first and last included), each with all eight headings.
  const std::size_t wanted = static_cast<std::size_t>(spec.count);
  const std::size_t m = std::min(points.size(), (wanted + kHeadings - 1) / kHeadings);
  for (std::size_t i = 0; i < m && out.size() < wanted; ++i) {
    const Eigen::Vector2d& p = points[m == 1 ? 0 : i * (points.size() - 1) / (m - 1)];
    for (int k = 0; k < kHeadings && out.size() < wanted; ++k) {
      const double heading = -kPi + 2 * kPi * k / kHeadings;
      out.push_back({{p.x(), p.y(), heading}, door_states(office, spec, static_cast<int>(out.size()))});
    }
  }
  return out;
}

EffectLevel parse_effect_level(const std::string& text) {
  EffectLevel level;
  const auto colon = text.find(':');
  level.name = text.substr(0, colon);
  if (!valid_level_name(level.name))
    throw std::invalid_argument("effect level '" + text + "': expected NAME[:key=value,...] with a name of letters, digits, '-' or '_'");
  if (colon != std::string::npos) level.effects = parse_effects(text.substr(colon + 1));
  return level;
}

namespace {

// write_dataset's checks of its spec and the output folder: refused before anything is written
// (the folders it writes are emptied).
void prepare(const DatasetSpec& spec) {
  if (spec.levels.empty()) throw std::invalid_argument("write_dataset: no effect level");
  for (std::size_t i = 0; i < spec.levels.size(); ++i) {
    if (!valid_level_name(spec.levels[i].name))
      throw std::invalid_argument("write_dataset: bad level name '" + spec.levels[i].name + "'");
    for (std::size_t j = 0; j < i; ++j)
      if (spec.levels[j].name == spec.levels[i].name)
        throw std::invalid_argument("write_dataset: level '" + spec.levels[i].name + "' named twice");
  }
  const std::filesystem::path& out = spec.out;
  if (std::filesystem::exists(out) && !std::filesystem::is_directory(out))
    throw std::runtime_error(out.string() + " exists and is not a folder");
  for (const char* sub : {"images", "labels", "depth", "previews"}) std::filesystem::remove_all(out / sub);
  std::filesystem::remove(out / "annotations.json");
  std::filesystem::create_directories(out);
}

// The camera's intrinsics, mount and pixel convention, as annotations.json's "camera".
nlohmann::ordered_json camera_json(const DatasetSpec& spec) {
  const robot::CameraIntrinsics& intr = spec.intrinsics;
  const double focal = 0.5 * intr.width / std::tan(0.5 * intr.horizontal_fov);
  nlohmann::ordered_json cam;
  cam["width"] = intr.width;
  cam["height"] = intr.height;
  cam["horizontal_fov_deg"] = round6(intr.horizontal_fov * 180.0 / kPi);
  cam["vertical_fov_deg"] = round6(2.0 * std::atan(0.5 * intr.height / focal) * 180.0 / kPi);
  cam["fx"] = round6(focal);
  cam["fy"] = round6(focal);
  cam["cx"] = 0.5 * intr.width;
  cam["cy"] = 0.5 * intr.height;
  cam["K"] = {{round6(focal), 0.0, 0.5 * intr.width}, {0.0, round6(focal), 0.5 * intr.height}, {0.0, 0.0, 1.0}};
  cam["near_m"] = intr.near_clip;
  cam["far_m"] = intr.far_clip;
  const Eigen::Vector3d t = spec.camera_mount.translation();
  const Eigen::Vector3d axis = spec.camera_mount.linear().col(0);
  cam["mount"] = {{"position_m", {round6(t.x()), round6(t.y()), round6(t.z())}},
                  {"pitch_deg", round6(std::asin(std::clamp(axis.z(), -1.0, 1.0)) * 180.0 / kPi)}};
  cam["convention"] =
      "pinhole, square pixels; pixel (0,0) = top-left corner of the top-left pixel; u = cx - fx*Y/X, "
      "v = cy - fy*Z/X for a point (X forward, Y left, Z up) in the camera frame (OpenCV K applies to "
      "x_cv = -Y, y_cv = -Z, z_cv = X)";
  return cam;
}

// One category per door colour (open), then one for every closed door (id: doors + 1).
nlohmann::ordered_json categories_json(const world::OfficeModel& office, int closed_category) {
  nlohmann::ordered_json cats = nlohmann::ordered_json::array();
  for (std::size_t d = 0; d < office.doors.size(); ++d) {
    const world::Door& door = office.doors[d];
    const world::Room& room = office.rooms[static_cast<std::size_t>(door.room_index)];
    cats.push_back({{"id", static_cast<int>(d) + 1},
                    {"name", colour_name(room.colour) + " door"},
                    {"supercategory", "door"},
                    {"door", d},
                    {"room", room.id},
                    {"room_name", room.name},
                    {"colour", {room.colour.r, room.colour.g, room.colour.b}},
                    {"hue_deg", round6(hue_of(room.colour))},
                    {"closed", false}});
  }
  cats.push_back({{"id", closed_category}, {"name", "closed door"}, {"supercategory", "door"}, {"door", -1},
                  {"room", 0}, {"room_name", ""}, {"colour", {0.0, 0.0, 0.0}}, {"hue_deg", 0.0}, {"closed", true}});
  return cats;
}

// Each door's geometry, written with every annotation of it: the doorway's centre (on the plan,
// at half the frame's height) and its frame's height.
struct DoorGeometry {
  Eigen::Vector3d centre;
  double frame_height = 0;
};

std::vector<DoorGeometry> door_geometry(const world::OfficeModel& office) {
  std::vector<DoorGeometry> door_geometry_of;
  for (std::size_t d = 0; d < office.doors.size(); ++d) {
    DoorGeometry g{door_centre(office, static_cast<int>(d)), 0.0};
    if (const int p = office.part_index(office.doors[d].frame_node); p >= 0) {
      const auto& b = office.parts[static_cast<std::size_t>(p)].bounds;
      g.frame_height = static_cast<double>(b.max().z()) - static_cast<double>(b.min().z());
    }
    door_geometry_of.push_back(g);
  }
  return door_geometry_of;
}

// One door seen in one image, as an annotation.
nlohmann::ordered_json annotation_json(const DoorInView& d, int id, int image_id, int closed_category,
                                       const world::OfficeModel& office, const DoorGeometry& g) {
  nlohmann::ordered_json a;
  a["id"] = id;
  a["image_id"] = image_id;
  a["category_id"] = d.open ? d.door + 1 : closed_category;
  a["bbox"] = {d.box.x0, d.box.y0, d.box.width(), d.box.height()};
  a["area"] = d.pixels;
  a["iscrowd"] = 0;
  a["door"] = d.door;
  a["room"] = d.room;
  a["open"] = d.open;
  a["pixels"] = d.pixels;
  a["unoccluded_pixels"] = d.unoccluded_pixels;
  a["visible_fraction"] = round6(d.visible_fraction);
  a["truncation"] = round6(d.truncation);
  a["occlusion"] = round6(d.occlusion);
  a["distance_m"] = round6(d.distance);
  a["range_m"] = round6(d.range);
  a["bearing_rad"] = round6(d.bearing);
  a["viewing_angle_rad"] = round6(d.viewing_angle);
  a["from_room"] = d.from_room;
  const world::Door& door = office.doors[static_cast<std::size_t>(d.door)];
  a["door_position_m"] = {round6(g.centre.x()), round6(g.centre.y()), round6(g.centre.z())};
  a["door_normal"] = {round6(door.into_room.x()), round6(door.into_room.y()), 0.0};
  a["frame_height_m"] = round6(g.frame_height);
  a["door_width_m"] = round6(door.width);
  return a;
}

// annotations.json up to its frames: the dataset (info), its lighting, camera, effect levels,
// label classes and encodings, and the categories.
nlohmann::ordered_json dataset_header(const world::OfficeModel& office, const std::vector<DatasetPose>& poses,
                                      const DatasetSpec& spec, const Lighting& lighting, int closed_category) {
  nlohmann::ordered_json doc;
  {
    auto& info = doc["info"];
    info["format"] = "officebot-frames/2";
    info["description"] = "officebot camera frames with labels, depth and door annotations";
    info["office"] = office.name;
    info["office_file"] = spec.office_file;
    info["poses"] = spec.poses;
    info["frames"] = poses.size();
    info["seed"] = spec.seed;
    info["closed_probability"] = spec.closed_probability;
  }
  doc["lighting"] = lighting_json(lighting);
  doc["camera"] = camera_json(spec);
  {
    auto& levels = doc["levels"];
    levels = nlohmann::ordered_json::array();
    for (const auto& l : spec.levels)
      levels.push_back({{"name", l.name}, {"spec", to_string(l.effects)}, {"effects", effects_json(l.effects)}});
  }
  {
    auto& classes = doc["label_classes"];
    const std::pair<int, const char*> names[] = {{0, "none"},       {1, "static"},     {2, "floor (instance = room id, 0 corridor)"},
                                                 {3, "door frame (instance = door index)"},
                                                 {4, "door panel (instance = door index)"},
                                                 {5, "lamp (instance = light index)"},
                                                 {6, "object (instance = object index)"}};
    classes = nlohmann::ordered_json::array();
    for (const auto& [id, name] : names) classes.push_back({{"class", id}, {"name", name}});
    doc["label_encoding"] = "16-bit PNG, value = class * 1000 + instance";
    doc["depth_encoding"] = "16-bit PNG, millimetres along the optical axis (z-depth), 0 = nothing";
  }
  doc["categories"] = categories_json(office, closed_category);
  return doc;
}

// What every frame's images and annotations are written against.
struct DatasetScene {
  const DatasetSpec& spec;
  const world::OfficeModel& office;
  std::vector<DoorGeometry> doors;   ///< per door: door_geometry(office)
  int closed_category = 0;           ///< the category of every closed door
};

// What write_dataset builds up frame by frame: the images and their annotations, their counts,
// and the image the camera effects are applied in (reused).
struct DatasetOutput {
  nlohmann::ordered_json images = nlohmann::ordered_json::array();
  nlohmann::ordered_json annotations = nlohmann::ordered_json::array();
  DatasetSummary summary;
  int annotation_id = 0;
  Image noisy;
};

// Frame i's images, one per effect level (its seeded camera effects over the clean colour), and
// their annotations: a door in view is annotated in every image of its frame.
void write_images(std::size_t i, const LabelledFrame& frame, const std::string& name, const DatasetScene& scene,
                  DatasetOutput& o) {
  const DatasetSpec& spec = scene.spec;
  const robot::CameraIntrinsics& intr = spec.intrinsics;
  const std::filesystem::path& out = spec.out;
  Image& noisy = o.noisy;
  for (std::size_t l = 0; l < spec.levels.size(); ++l) {
    const EffectLevel& level = spec.levels[l];
    noisy = frame.colour;
    Rng noise = effects_stream(spec.seed, i, level.name);
    apply_effects(level.effects, noisy, noise);
    const std::string file = "images/" + level.name + "/" + name;
    write_png(noisy, out / file);
    const int image_id = static_cast<int>(i * spec.levels.size() + l) + 1;
    o.images.push_back({{"id", image_id},
                        {"frame_id", i + 1},
                        {"file_name", file},
                        {"width", intr.width},
                        {"height", intr.height},
                        {"level", level.name},
                        {"label_file", "labels/" + name},
                        {"depth_file", "depth/" + name}});
    ++o.summary.images;
    for (const DoorInView& d : frame.doors) {
      const DoorGeometry& g = scene.doors[static_cast<std::size_t>(d.door)];
      o.annotations.push_back(annotation_json(d, ++o.annotation_id, image_id, scene.closed_category, scene.office, g));
      ++o.summary.annotations;
    }
  }
}

}  // namespace

DatasetSummary write_dataset(const world::OfficeModel& office, const std::vector<DatasetPose>& poses,
                             const DatasetSpec& spec) {
  const auto started = std::chrono::steady_clock::now();
  prepare(spec);
  const std::filesystem::path& out = spec.out;
  const robot::CameraIntrinsics& intr = spec.intrinsics;
  const Lighting lighting = spec.lighting ? *spec.lighting : office_lighting(office);
  const int closed_category = static_cast<int>(office.doors.size()) + 1;
  nlohmann::ordered_json doc = dataset_header(office, poses, spec, lighting, closed_category);
  OsmesaCamera camera(office, lighting);
  const DatasetScene dataset{spec, office, door_geometry(office), closed_category};
  world::SceneState scene;
  scene.light_on.assign(office.lights.size(), true);
  scene.object_motion.assign(office.objects.size(), Eigen::Isometry3d::Identity());
  LabelledFrame frame;
  std::vector<std::uint16_t> depth_mm;
  // Filled separately: ordered_json keeps its keys in a vector, so references into `doc` would
  // not survive the insertion of the next key.
  nlohmann::ordered_json frames_json = nlohmann::ordered_json::array();
  DatasetOutput o;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const DatasetPose& pose = poses[i];
    scene.door_open = pose.door_open;
    const Eigen::Isometry3d base = Eigen::Translation3d(pose.base.x, pose.base.y, 0.0) *
                                   Eigen::AngleAxisd(pose.base.theta, Eigen::Vector3d::UnitZ());
    const Eigen::Isometry3d camera_to_world = base * spec.camera_mount;
    camera.capture_labelled(scene, camera_to_world, intr, frame);
    const std::string name = frame_name(static_cast<int>(i));
    write_png16(frame.labels, intr.width, intr.height, out / "labels" / name);
    depth_mm.resize(frame.depth.size());
    for (std::size_t k = 0; k < frame.depth.size(); ++k)
      depth_mm[k] = static_cast<std::uint16_t>(std::clamp(std::lround(frame.depth[k] * 1000.0), 0L, 65535L));
    write_png16(depth_mm, intr.width, intr.height, out / "depth" / name);
    if (spec.previews) write_png(label_preview(frame.labels, intr.width, intr.height, office), out / "previews" / name);

    nlohmann::ordered_json f;
    f["id"] = i + 1;
    f["pose"] = {round6(pose.base.x), round6(pose.base.y), round6(pose.base.theta)};
    nlohmann::ordered_json m = nlohmann::ordered_json::array();
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m.push_back(round6(camera_to_world.matrix()(r, c)));
    f["camera_to_world"] = m;
    f["doors_open"] = pose.door_open;
    f["label_file"] = "labels/" + name;
    f["depth_file"] = "depth/" + name;
    frames_json.push_back(std::move(f));

    write_images(i, frame, name, dataset, o);
    ++o.summary.frames;
    if (spec.progress) spec.progress(i + 1);
  }
  doc["frames"] = std::move(frames_json);
  doc["images"] = std::move(o.images);
  doc["annotations"] = std::move(o.annotations);
  // Last and atomic: a folder with annotations.json is a whole dataset.
  const std::string text = doc.dump(1) + "\n";
  const auto tmp = out / ".annotations.json.tmp";
  {
    std::ofstream file(tmp, std::ios::binary | std::ios::trunc);
    file << text;
    if (!file.flush()) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, out / "annotations.json");
  o.summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return o.summary;
}

}  // namespace officebot::render
