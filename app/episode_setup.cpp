#include "episode_setup.hpp"

#include "officebot/behaviour/loader.hpp"

namespace officebot::app {

Loaded::Loaded(const EpisodeFiles& files)
    : office(world::load_office(files.office)),
      model(robot::load_robot(files.robot)),
      modules(behaviour::load_module_set(files.modules, files.network)),
      perception_config(perception::load_perception_config(files.perception)) {
  if (!modules.find("go-to-room") || !modules.find("find-objects")) {
    throw SetupError(files.modules.string() + " lacks the task modules go-to-room and find-objects");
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

}  // namespace officebot::app
