#include "officebot/world/office.hpp"

#include "officebot/world/floor.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "officebot/core/yaml.hpp"

namespace officebot::world {

int OfficeModel::room_index(int id) const {
  for (std::size_t i = 0; i < rooms.size(); ++i) {
    if (rooms[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

int OfficeModel::room_at(const Eigen::Vector2d& p) const {
  for (const auto& r : rooms) {
    if (r.region.contains(p)) return r.id;
  }
  return 0;
}

const StartPose* OfficeModel::start(const std::string& start_name) const {
  for (const auto& s : starts) {
    if (s.name == start_name) return &s;
  }
  return nullptr;
}

bool OfficeModel::is_floor(const std::string& node) const {
  for (const auto& n : corridor_floor_nodes) {
    if (n == node) return true;
  }
  for (const auto& r : rooms) {
    for (const auto& n : r.floor_nodes) {
      if (n == node) return true;
    }
  }
  return false;
}

int OfficeModel::part_index(const std::string& node) const {
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (parts[i].node == node) return static_cast<int>(i);
  }
  return -1;
}

namespace {

// The mesh's up axis to ours (z up): y-up files map (x, y, z) -> (x, -z, y).
Eigen::Matrix3f up_to_z(char up) {
  Eigen::Matrix3f m = Eigen::Matrix3f::Identity();
  if (up == 'y') m << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  return m;
}

void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, const Eigen::Matrix3f& axes,
             float unit, std::vector<MeshPart>& out) {
  const aiMatrix4x4 transform = parent * node->mTransformation;
  aiMatrix3x3 normal_m(transform);
  normal_m.Inverse().Transpose();
  for (unsigned k = 0; k < node->mNumMeshes; ++k) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[k]];
    MeshPart part;
    part.node = node->mName.C_Str();
    if (mesh->mMaterialIndex < scene->mNumMaterials) {
      aiColor4D c(0.8f, 0.8f, 0.8f, 1.0f);
      scene->mMaterials[mesh->mMaterialIndex]->Get(AI_MATKEY_COLOR_DIFFUSE, c);
      part.colour = {c.r, c.g, c.b};
    }
    part.positions.reserve(mesh->mNumVertices);
    part.normals.reserve(mesh->mNumVertices);
    part.bounds.setEmpty();
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = transform * mesh->mVertices[v];
      Eigen::Vector3f q = unit * (axes * Eigen::Vector3f(p.x, p.y, p.z));
      part.positions.push_back(q);
      part.bounds.extend(q);
      Eigen::Vector3f n(0, 0, 1);
      if (mesh->HasNormals()) {
        const aiVector3D nn = normal_m * mesh->mNormals[v];
        n = (axes * Eigen::Vector3f(nn.x, nn.y, nn.z)).normalized();
      }
      part.normals.push_back(n);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      for (int i = 0; i < 3; ++i) part.indices.push_back(face.mIndices[i]);
    }
    if (!part.indices.empty()) out.push_back(std::move(part));
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect(scene, node->mChildren[c], transform, axes, unit, out);
}

Rgb parse_colour(const YamlDoc& doc, const YAML::Node& node, std::string_view what) {
  const auto v = doc.numbers(node, 3, what);
  for (double c : v) {
    if (c < 0.0 || c > 1.0) doc.fail(node, "expected colour channels in [0, 1] for " + std::string(what));
  }
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

Eigen::Vector2d vec2(const YamlDoc& doc, const YAML::Node& map, std::string_view key) {
  const auto v = doc.numbers(map, key, 2);
  return {v[0], v[1]};
}

// A YAML reference to a mesh node: the node must exist, and may be claimed only once.
struct NodeClaims {
  const YamlDoc& doc;
  std::vector<MeshPart>& parts;
  std::set<std::string> claimed;

  std::vector<int> claim(const YAML::Node& ref, PartRole role, int owner) {
    const std::string name = doc.as_string(ref, "a mesh node name");
    std::vector<int> found;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      if (parts[i].node == name) found.push_back(static_cast<int>(i));
    }
    if (found.empty()) doc.fail(ref, "unknown mesh node '" + name + "' (not in the mesh file)");
    if (!claimed.insert(name).second) doc.fail(ref, "mesh node '" + name + "' is named twice");
    for (int i : found) {
      parts[i].role = role;
      parts[i].owner = owner;
    }
    return found;
  }
};

Eigen::AlignedBox3f bounds_of(const std::vector<MeshPart>& parts, const std::vector<int>& which) {
  Eigen::AlignedBox3f b;
  b.setEmpty();
  for (int i : which) b.extend(parts[i].bounds);
  return b;
}

}  // namespace

std::vector<MeshPart> load_mesh_parts(const std::filesystem::path& mesh_file, char up_axis, double unit) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(mesh_file.string(), aiProcess_Triangulate | aiProcess_GenNormals |
                                                                   aiProcess_JoinIdenticalVertices |
                                                                   aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0) {
    throw LoadError({mesh_file.string(), 0, 0}, std::string("cannot load the mesh: ") + importer.GetErrorString());
  }
  std::vector<MeshPart> parts;
  collect(scene, scene->mRootNode, aiMatrix4x4(), up_to_z(up_axis), static_cast<float>(unit), parts);
  if (parts.empty()) throw LoadError({mesh_file.string(), 0, 0}, "the mesh holds no triangles");
  for (const auto& p : parts) {
    for (const auto& v : p.positions) {
      if (!v.allFinite()) throw LoadError({mesh_file.string(), 0, 0}, "node '" + p.node + "' has a non-finite vertex");
    }
  }
  return parts;
}

namespace {

// The mesh first: every later reference is checked against its nodes.
void read_mesh(const YamlDoc& doc, const YAML::Node& root, OfficeModel& office) {
  const YAML::Node mesh = doc.child(root, "mesh");
  doc.expect_map(mesh, {"file", "up", "unit"});
  const YAML::Node file_node = doc.child(mesh, "file");
  office.mesh_file = doc.folder() / doc.as_string(file_node, "file");
  const std::string up = doc.string_or(mesh, "up", "z");
  if (up != "z" && up != "y") doc.fail(mesh["up"], "expected 'up: z' or 'up: y', got '" + up + "'");
  const double unit = doc.number_in_or(mesh, "unit", 1e-6, 1e6, 1.0);
  if (!std::filesystem::is_regular_file(office.mesh_file)) {
    doc.fail(file_node, "mesh file '" + office.mesh_file.string() + "' not found");
  }
  try {
    office.parts = load_mesh_parts(office.mesh_file, up[0], unit);
  } catch (const LoadError& e) {
    doc.fail(file_node, e.what());
  }
}

void read_corridor(const YamlDoc& doc, const YAML::Node& root, OfficeModel& office, NodeClaims& claims) {
  if (root["corridor"]) {
    const YAML::Node corridor = root["corridor"];
    doc.expect_map(corridor, {"floor", "colour"});
    if (corridor["floor"]) {
      doc.expect_sequence(corridor["floor"], "mesh node names");
      for (const auto& n : corridor["floor"]) {
        for (int i : claims.claim(n, PartRole::Static, -1)) office.corridor_colour = office.parts[i].colour;
        office.corridor_floor_nodes.push_back(n.Scalar());
      }
    }
    if (corridor["colour"]) office.corridor_colour = parse_colour(doc, corridor["colour"], "colour");
  }
}

// Optional: `lighting: NAME` or `lighting: {preset: NAME, background: [r, g, b]}`.
void read_lighting(const YamlDoc& doc, const YAML::Node& root, OfficeModel& office) {
  if (const YAML::Node ln = root["lighting"]) {
    const auto check_preset = [&](const YAML::Node& node) -> std::string {
      const std::string name = doc.as_string(node, "lighting preset");
      std::string names;
      for (const char* p : kLightingPresets) {
        if (name == p) return name;
        names += names.empty() ? std::string(p) : ", " + std::string(p);
      }
      doc.fail(node, "unknown lighting preset '" + name + "' (expected one of " + names + ")");
    };
    if (ln.IsMap()) {
      doc.expect_map(ln, {"preset", "background"});
      if (ln["preset"]) office.lighting.preset = check_preset(ln["preset"]);
      if (ln["background"]) office.lighting.background = parse_colour(doc, ln["background"], "background");
    } else {
      office.lighting.preset = check_preset(ln);
    }
  }
}

// A room's id, name, region (overlapping no other's) and floor nodes.
Room read_room_head(const YamlDoc& doc, const YAML::Node& rn, const OfficeModel& office, NodeClaims& claims) {
  Room room;
  room.id = static_cast<int>(doc.integer(rn, "id"));
  if (room.id <= 0) doc.fail(rn["id"], "room ids are positive integers (0 stands for the corridor)");
  if (office.room_index(room.id) >= 0) doc.fail(rn["id"], "duplicate room id " + std::to_string(room.id));
  room.name = doc.string_or(rn, "name", "room " + std::to_string(room.id));
  const YAML::Node region = doc.child(rn, "region");
  doc.expect_map(region, {"min", "max"});
  const Eigen::Vector2d lo = vec2(doc, region, "min"), hi = vec2(doc, region, "max");
  if (!(hi.array() > lo.array()).all()) doc.fail(region, "region 'max' must exceed 'min' on both axes");
  room.region = Eigen::AlignedBox2d(lo, hi);
  for (const auto& other : office.rooms) {
    const Eigen::AlignedBox2d overlap = other.region.intersection(room.region);
    if (!overlap.isEmpty() && overlap.sizes().minCoeff() > 1e-9) {
      doc.fail(region, room.name + " overlaps " + other.name + " (regions must not overlap)");
    }
  }
  if (rn["floor"]) {
    doc.expect_sequence(rn["floor"], "mesh node names");
    for (const auto& n : rn["floor"]) {
      claims.claim(n, PartRole::Static, -1);
      room.floor_nodes.push_back(n.Scalar());
    }
  }
  return room;
}

// The room's door (a room without one cannot be entered), on the boundary of its region, and
// the room's colour, its door frame's.
Door read_door(const YamlDoc& doc, const YAML::Node& rn, const OfficeModel& office, NodeClaims& claims, Room& room) {
  if (!rn["door"]) doc.fail(rn, room.name + " has no door (expected a 'door' with 'frame' and 'panel' nodes)");
  const YAML::Node dn = rn["door"];
  doc.expect_map(dn, {"frame", "panel", "open"});
  Door door;
  door.room = room.id;
  door.room_index = static_cast<int>(office.rooms.size());
  const int door_index = static_cast<int>(office.doors.size());
  const auto frame = claims.claim(doc.child(dn, "frame"), PartRole::DoorFrame, door_index);
  const auto panel = claims.claim(doc.child(dn, "panel"), PartRole::DoorPanel, door_index);
  door.frame_node = dn["frame"].Scalar();
  door.panel_node = dn["panel"].Scalar();
  door.open = doc.boolean_or(dn, "open", true);
  const Eigen::AlignedBox3f pb = bounds_of(office.parts, panel);
  const Eigen::Vector3f size = pb.sizes();
  door.centre = pb.center().head<2>().cast<double>();
  door.width = std::max(size.x(), size.y());
  // The doorway's normal is the panel's thin axis, pointing into the room.
  Eigen::Vector2d normal = size.x() < size.y() ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1);
  if (normal.dot(room.region.center() - door.centre) < 0) normal = -normal;
  door.into_room = normal;
  const Eigen::Vector2d nearest = door.centre.cwiseMax(room.region.min()).cwiseMin(room.region.max());
  const double edge = std::min((door.centre - room.region.min()).cwiseAbs().minCoeff(),
                               (door.centre - room.region.max()).cwiseAbs().minCoeff());
  if ((nearest - door.centre).norm() > 0.05 || edge > 0.05) {
    doc.fail(dn["panel"], "the door panel of " + room.name + " is not on the boundary of its region");
  }

  // The room's colour is its door frame's material unless the file says it.
  room.colour = office.parts[frame.front()].colour;
  if (rn["colour"]) {
    const Rgb c = parse_colour(doc, rn["colour"], "colour");
    if (std::abs(c.r - room.colour.r) > 0.1f || std::abs(c.g - room.colour.g) > 0.1f ||
        std::abs(c.b - room.colour.b) > 0.1f) {
      doc.fail(rn["colour"], "colour differs from the door frame's material colour in the mesh");
    }
    room.colour = c;
  }
  return door;
}

void read_light(const YamlDoc& doc, const YAML::Node& rn, const Room& room, OfficeModel& office, NodeClaims& claims) {
  if (rn["light"]) {
    const YAML::Node ln = rn["light"];
    doc.expect_map(ln, {"id", "position", "intensity", "lamp"});
    Light light;
    light.id = doc.string_or(ln, "id", "light" + std::to_string(room.id));
    light.room = room.id;
    const auto p = doc.numbers(ln, "position", 3);
    light.position = {p[0], p[1], p[2]};
    light.intensity = doc.number_in_or(ln, "intensity", 0.0, 100.0, 1.0);
    if (ln["lamp"]) {
      claims.claim(ln["lamp"], PartRole::Lamp, static_cast<int>(office.lights.size()));
      light.lamp_node = ln["lamp"].Scalar();
    }
    if (!room.region.contains(light.position.head<2>())) doc.fail(ln["position"], "the light is outside " + room.name);
    office.lights.push_back(light);
  }
}

void read_places(const YamlDoc& doc, const YAML::Node& rn, const Room& room, OfficeModel& office) {
  if (rn["places"]) {
    doc.expect_sequence(rn["places"], "places");
    for (const auto& pn : rn["places"]) {
      doc.expect_map(pn, {"id", "position", "radius"});
      Place place{doc.string(pn, "id"), room.id, vec2(doc, pn, "position"), doc.number_in_or(pn, "radius", 0.005, 1.0, 0.05)};
      if (!room.region.contains(place.position)) doc.fail(pn["position"], "place '" + place.id + "' is outside " + room.name);
      office.places.push_back(place);
    }
  }
}

void read_objects(const YamlDoc& doc, const YAML::Node& rn, const Room& room, OfficeModel& office, NodeClaims& claims) {
  if (rn["objects"]) {
    doc.expect_sequence(rn["objects"], "objects");
    for (const auto& on : rn["objects"]) {
      doc.expect_map(on, {"id", "node", "mass"});
      Object obj;
      obj.id = doc.string(on, "id");
      for (const auto& o : office.objects) {
        if (o.id == obj.id) doc.fail(on["id"], "duplicate object id '" + obj.id + "'");
      }
      const auto which = claims.claim(doc.child(on, "node"), PartRole::Object, static_cast<int>(office.objects.size()));
      obj.node = on["node"].Scalar();
      obj.part = which.front();
      obj.mass = doc.number_in_or(on, "mass", 1e-4, 1.0, 0.005);
      const Eigen::AlignedBox3f b = bounds_of(office.parts, which);
      obj.radius = 0.5 * std::max(b.sizes().x(), b.sizes().y());
      obj.height = b.sizes().z();
      obj.position = Eigen::Vector3d(b.center().x(), b.center().y(), b.min().z());
      if (!room.region.contains(obj.position.head<2>())) doc.fail(on["node"], "object '" + obj.id + "' is outside " + room.name);
      office.objects.push_back(obj);
    }
  }
}

void read_starts(const YamlDoc& doc, const YAML::Node& root, OfficeModel& office) {
  if (root["starts"]) {
    const YAML::Node starts = root["starts"];
    doc.expect_sequence(starts, "start poses");
    const FloorArea floor = FloorArea::whole(office);
    for (const auto& sn : starts) {
      doc.expect_map(sn, {"name", "pose"});
      StartPose s;
      s.name = doc.string(sn, "name");
      if (office.start(s.name) != nullptr) doc.fail(sn["name"], "duplicate start pose '" + s.name + "'");
      const auto p = doc.numbers(sn, "pose", 3);
      s.pose = {p[0], p[1], p[2] * std::numbers::pi / 180.0};
      // On a floor triangle: an L-shaped office's bounding box also holds ground outside it.
      if (!floor.contains(Eigen::Vector2d(p[0], p[1]))) {
        doc.fail(sn["pose"], "start pose '" + s.name + "' is outside the office (on no floor node)");
      }
      office.starts.push_back(s);
    }
  }
}

OfficeModel office_from(const YamlDoc& doc, const std::filesystem::path& yaml_file) {
  const YAML::Node& root = doc.root();
  doc.expect_map(root, {"format", "name", "mesh", "corridor", "rooms", "starts", "lighting"});
  doc.expect_format("officebot-office", 1);

  OfficeModel office;
  office.source = yaml_file;
  office.name = doc.string_or(root, "name", yaml_file.stem().string());
  read_mesh(doc, root, office);
  NodeClaims claims{doc, office.parts, {}};
  read_corridor(doc, root, office, claims);
  read_lighting(doc, root, office);

  const YAML::Node rooms = doc.child(root, "rooms");
  doc.expect_sequence(rooms, "rooms");
  if (rooms.size() == 0) doc.fail(rooms, "an office needs at least one room");
  for (const auto& rn : rooms) {
    doc.expect_map(rn, {"id", "name", "colour", "region", "floor", "door", "light", "places", "objects"});
    Room room = read_room_head(doc, rn, office, claims);
    const Door door = read_door(doc, rn, office, claims, room);
    read_light(doc, rn, room, office, claims);
    read_places(doc, rn, room, office);
    read_objects(doc, rn, room, office, claims);
    office.doors.push_back(door);
    office.rooms.push_back(room);
  }

  office.bounds.setEmpty();
  for (const auto& p : office.parts) office.bounds.extend(p.bounds);
  read_starts(doc, root, office);
  return office;
}

}  // namespace

OfficeModel load_office(const std::filesystem::path& yaml_file) { return office_from(YamlDoc::load(yaml_file), yaml_file); }

OfficeModel parse_office(const std::string& text, const std::string& name, const std::filesystem::path& folder) {
  return office_from(YamlDoc::parse(text, name, folder), folder / name);
}

}  // namespace officebot::world
