// A downstream program that runs the lab's `delivery` kind from the installed engine: it registers
// officebot::trials' kinds with media of its own (render::trial_media() wrapped to count what the
// kinds ask of it), writes an experiment over the installed assets, runs it through the lab's
// runner and checks its numbers. Usage: trial ASSETS_DIR OUT_DIR.
// Exit 0 when every check holds, 1 when one fails, 2 on bad input.
#include <atomic>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "officebot/lab/cluster.hpp"
#include "officebot/lab/kind.hpp"
#include "officebot/lab/runner.hpp"
#include "officebot/lab/spec.hpp"
#include "officebot/render/trial_media.hpp"
#include "officebot/trials/kinds.hpp"
#include "officebot/trials/offices.hpp"

namespace ob = officebot;
namespace fs = std::filesystem;

namespace {

// The renderer's media, counting the cameras and noisy cameras the kinds make.
class CountingMedia final : public ob::trials::Media {
 public:
  explicit CountingMedia(std::shared_ptr<const ob::trials::Media> inner) : inner_(std::move(inner)) {}
  std::unique_ptr<ob::robot::CameraPort> camera(const ob::world::OfficeModel& office, const ob::trials::CameraLight& light) const override {
    ++cameras;
    return inner_->camera(office, light);
  }
  void check_light(const ob::trials::CameraLight& light) const override { inner_->check_light(light); }
  std::string camera_effects(const nlohmann::json& noise) const override { return inner_->camera_effects(noise); }
  std::unique_ptr<ob::robot::CameraPort> noisy_camera(ob::robot::CameraPort& inner, const nlohmann::json& noise,
                                                      std::uint64_t seed) const override {
    ++noisy;
    return inner_->noisy_camera(inner, noise, seed);
  }
  std::unique_ptr<ob::trials::Recorder> video(const ob::world::World& world, const ob::robot::RobotModel& model,
                                              const ob::trials::VideoRequest& request) const override {
    return inner_->video(world, model, request);
  }
  std::unique_ptr<ob::trials::Recorder> replay(const ob::world::World& world, const ob::trials::ReplayRequest& request) const override {
    return inner_->replay(world, request);
  }
  mutable std::atomic<int> cameras{0}, noisy{0};

 private:
  std::shared_ptr<const ob::trials::Media> inner_;
};

int check(bool ok, const std::string& what) {
  if (!ok) std::fprintf(stderr, "trial: FAILED: %s\n", what.c_str());
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: trial ASSETS_DIR OUT_DIR\n");
    return 2;
  }
  const fs::path assets = fs::absolute(argv[1]);
  const fs::path out = fs::absolute(argv[2]);
  try {
    fs::create_directories(out);
    const fs::path file = out / "downstream.yaml";
    std::ofstream(file) << "format: officebot-experiment/1\nname: downstream\n"
                        << "office: " << (assets / "office/office.yaml").string() << "\n"
                        << "robot: " << (assets / "robots/khepera2.yaml").string() << "\n"
                        << "modules: " << (assets / "networks/paper.yaml").string() << "\n"
                        << "kind: delivery\nseed: 5\nrepetitions: 2\n"
                        << "params: {from: 2, to: 1, start: corridor, max_steps: 150, faults: {camera_noise: 4}}\n";
    ob::lab::Registry registry;
    ob::lab::register_builtin_kinds(registry);
    auto media = std::make_shared<CountingMedia>(ob::render::trial_media());
    ob::trials::register_trial_kinds(registry, std::make_shared<ob::trials::OfficeCatalogue>(assets / "office"), media);
    const ob::lab::Plan plan = ob::lab::load_plan(file, registry);
    ob::lab::RunOptions o;
    o.out = out / "results";
    o.jobs = 1;
    o.progress = false;
    o.experiment_file = file;
    ob::lab::Cluster one;
    (void)ob::lab::run_plan(plan, registry, o, one);
    std::ifstream in(out / "results" / "results.json");
    std::stringstream text;
    text << in.rdbuf();
    const nlohmann::json results = nlohmann::json::parse(text.str());
    const auto& trials = results.at("trials");
    long steps = 0;
    for (const auto& t : trials) steps += t.at("metrics").at("steps").get<long>();
    std::printf("trials %zu steps %ld cameras %d noisy %d\n", trials.size(), steps, media->cameras.load(), media->noisy.load());
    int failed = 0;
    failed += check(trials.size() == 2, "two trials");
    failed += check(steps == 300, "150 steps each (the cap: the robot is still looking for room 2's door)");
    failed += check(media->cameras == 1, "one camera for the one worker and office");
    failed += check(media->noisy == 2, "a noisy camera per trial (camera_noise: 4)");
    return failed == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "trial: %s\n", e.what());
    return 2;
  }
}
