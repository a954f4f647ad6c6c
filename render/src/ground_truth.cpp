#include "officebot/render/ground_truth.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace officebot::render {

std::vector<std::uint16_t> part_labels(const world::OfficeModel& office) {
  std::unordered_map<std::string, int> floor_room;
  for (const auto& node : office.corridor_floor_nodes) floor_room[node] = 0;
  for (const auto& room : office.rooms) {
    if (room.id < 0 || room.id >= kLabelStride)
      throw std::invalid_argument("part_labels: room id " + std::to_string(room.id) + " does not fit a label (0-999)");
    for (const auto& node : room.floor_nodes) floor_room[node] = room.id;
  }
  std::vector<std::uint16_t> labels;
  labels.reserve(office.parts.size());
  for (const auto& part : office.parts) {
    // The same fallback as SceneRenderer: a part claiming a missing owner is plain static geometry.
    const std::size_t owners = part.role == world::PartRole::Object ? office.objects.size()
                               : part.role == world::PartRole::Lamp ? office.lights.size()
                                                                    : office.doors.size();
    const bool owned = part.owner >= 0 && static_cast<std::size_t>(part.owner) < owners;
    if (owned && part.owner >= kLabelStride)
      throw std::invalid_argument("part_labels: part '" + part.node + "' owner index does not fit a label (0-999)");
    LabelClass c = LabelClass::Static;
    int instance = 0;
    switch (part.role) {
      case world::PartRole::DoorFrame: c = LabelClass::DoorFrame; break;
      case world::PartRole::DoorPanel: c = LabelClass::DoorPanel; break;
      case world::PartRole::Lamp: c = LabelClass::Lamp; break;
      case world::PartRole::Object: c = LabelClass::Object; break;
      case world::PartRole::Static: break;
    }
    if (c != LabelClass::Static) {
      if (owned) {
        instance = part.owner;
      } else {
        c = LabelClass::Static;
      }
    }
    if (c == LabelClass::Static) {
      if (const auto it = floor_room.find(part.node); it != floor_room.end()) {
        c = LabelClass::Floor;
        instance = it->second;
      }
    }
    labels.push_back(make_label(c, instance));
  }
  return labels;
}

Eigen::Vector3d door_centre(const world::OfficeModel& office, int door) {
  const world::Door& d = office.doors.at(static_cast<std::size_t>(door));
  double z = 0.05;
  const int part = office.part_index(d.frame_node);
  if (part >= 0) {
    const auto& b = office.parts[static_cast<std::size_t>(part)].bounds;
    z = 0.5 * (static_cast<double>(b.min().z()) + static_cast<double>(b.max().z()));
  }
  return {d.centre.x(), d.centre.y(), z};
}

void door_geometry(const world::OfficeModel& office, int door, const Eigen::Isometry3d& camera_to_world,
                   DoorInView& out) {
  const world::Door& d = office.doors.at(static_cast<std::size_t>(door));
  const Eigen::Vector3d centre = door_centre(office, door);
  const Eigen::Vector3d eye = camera_to_world.translation();
  const Eigen::Vector3d c = camera_to_world.inverse(Eigen::Isometry) * centre;
  out.distance = (centre - eye).head<2>().norm();
  out.range = (centre - eye).norm();
  out.bearing = std::atan2(c.y(), c.x());
  // Angle between the line of sight (on the plan) and the door's normal, folded into [0, pi/2].
  const Eigen::Vector2d sight = (centre - eye).head<2>();
  const double n = sight.norm();
  out.viewing_angle = n > 0 ? std::acos(std::min(1.0, std::fabs(sight.dot(d.into_room)) / n)) : 0.0;
  // Seen from the room when the eye is on the into_room side of the doorway.
  out.from_room = (eye.head<2>() - d.centre).dot(d.into_room) > 0;
}

Image label_preview(const std::vector<std::uint16_t>& labels, int width, int height, const world::OfficeModel& office) {
  Image image(width, height);
  auto byte = [](float v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
  auto room_colour = [&](int id) -> world::Rgb {
    const int r = office.room_index(id);
    return r >= 0 ? office.rooms[static_cast<std::size_t>(r)].colour : office.corridor_colour;
  };
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::uint16_t l = labels[static_cast<std::size_t>(y) * width + x];
      const int i = label_instance(l);
      world::Rgb c{0.05f, 0.05f, 0.15f};
      switch (label_class(l)) {
        case LabelClass::None: break;
        case LabelClass::Static: c = {0.6f, 0.6f, 0.6f}; break;
        case LabelClass::Floor: {
          const world::Rgb k = i == 0 ? world::Rgb{0.35f, 0.35f, 0.35f} : room_colour(i);
          c = {0.5f + 0.5f * k.r, 0.5f + 0.5f * k.g, 0.5f + 0.5f * k.b};
          break;
        }
        case LabelClass::DoorFrame:
          c = static_cast<std::size_t>(i) < office.doors.size() ? room_colour(office.doors[static_cast<std::size_t>(i)].room)
                                                                : world::Rgb{1, 0, 1};
          break;
        case LabelClass::DoorPanel: c = {0.35f, 0.0f, 0.0f}; break;
        case LabelClass::Lamp: c = {1.0f, 1.0f, 1.0f}; break;
        case LabelClass::Object: c = {0.9f, 0.1f, 0.9f}; break;
      }
      std::uint8_t* p = image.at(x, y);
      p[0] = byte(c.r);
      p[1] = byte(c.g);
      p[2] = byte(c.b);
    }
  return image;
}

}  // namespace officebot::render
