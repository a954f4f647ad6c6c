#include "officebot/sim/step.hpp"

namespace officebot::sim {

EpisodeResult run_episode(EpisodeParts parts, const Controller& controller, const EpisodeConfig& config,
                          const std::vector<StepObserver*>& observers) {
  const Rng seed(config.seed);
  Rng ir_noise = seed.derive("ir");
  Rng light_noise = seed.derive("light");
  const world::OfficeModel& office = parts.world.office();

  EpisodeResult result;
  result.final_pose = parts.robot.pose();
  result.path.emplace_back(result.final_pose.x, result.final_pose.y);
  Image frame;
  for (long step = 1; step <= config.steps; ++step) {
    StepRecord rec;
    rec.step = step;
    // Sense.
    {
      rec.senses.ir = parts.robot.read_ir(ir_noise);
      rec.senses.light = parts.robot.read_light(light_noise);
      rec.senses.object_present = parts.robot.gripper().object_present;
      if (parts.camera != nullptr && config.camera_every > 0 && (step - 1) % config.camera_every == 0) {
        parts.camera->capture_into(parts.world.scene(), parts.robot.camera_pose(), parts.robot.model().camera, frame);
        rec.senses.frame = &frame;
      }
    }
    // Control.
    rec.command = controller(rec.senses);
    // Act.
    parts.robot.set_wheels(rec.command.left, rec.command.right);
    // Physics.
    {
      parts.world.step();
      parts.robot.after_step();
    }
    // Record.
    {
      rec.time = parts.world.time();
      rec.pose = parts.robot.pose();
      rec.odometry = parts.robot.odometry();
      rec.room = office.room_at({rec.pose.x, rec.pose.y});
      const Eigen::Vector2d at(rec.pose.x, rec.pose.y);
      result.path_length += (at - result.path.back()).norm();
      result.path.push_back(at);
      for (StepObserver* o : observers) o->on_step(rec);
    }
    result.steps = step;
    result.final_pose = rec.pose;
  }
  return result;
}

}  // namespace officebot::sim
