#include "officebot/trials/episode_setup.hpp"

#include "officebot/behaviour/loader.hpp"

namespace officebot::trials {

Loaded::Loaded(const EpisodeFiles& files)
    : office(world::load_office(files.office)),
      model(robot::load_robot(files.robot)),
      modules(behaviour::load_module_set(files.modules, files.network)),
      perception_config(perception::load_perception_config(files.perception)) {
  if (!modules.find("go-to-room") || !modules.find("find-objects")) {
    throw SetupError(files.modules.string() + " lacks the task modules go-to-room and find-objects");
  }
  // The office's room ids are go-to-room's targets: parameters of domain "rooms" take exactly
  // them, and a module that caps its room parameter below the office's rooms is refused here,
  // before any episode runs (not mid-run, when the planner first sends the robot to room 5).
  std::vector<std::string> rooms;
  for (const auto& r : office.rooms) rooms.push_back(std::to_string(r.id));
  modules.set_domain("rooms", rooms);
  for (const auto& room : rooms) {
    if (auto why = modules.refusal("go-to-room", {{"room", room}})) {
      throw SetupError(files.modules.string() + ": go-to-room cannot go to room " + room + " of " + office.name + ": " + *why +
                       " (declare the parameter {name: room, domain: rooms} to take the office's rooms)");
    }
  }
  // Vocabulary mismatches (a proposition perception does not compute, an unknown primitive).
  try {
    perceiver.emplace(modules.vocabulary(), model, perception_config);
    primitives.emplace(modules.vocabulary().primitives, model);
  } catch (const std::invalid_argument& e) {
    throw SetupError(e.what());
  }
}

perception::Perceiver& Loaded::fresh_perceiver() {
  perceiver.reset();
  return perceiver.emplace(modules.vocabulary(), model, perception_config);
}

}  // namespace officebot::trials
