#include "inputs.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "officebot/behaviour/loader.hpp"
#include "officebot/core/error.hpp"
#include "officebot/core/yaml.hpp"
#include "officebot/lab/kind.hpp"
#include "officebot/lab/spec.hpp"
#include "officebot/planner/library.hpp"
#include "officebot/planner/settings.hpp"
#include "officebot/planner/task_file.hpp"
#include "officebot/robot/robot.hpp"
#include "officebot/world/office.hpp"

namespace officebot::fuzz {
namespace {

namespace fs = std::filesystem;

// A loaded model that breaks a promise of its header is a finding, like a crash: say which and abort.
void require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "officebot fuzz: the loaded model breaks an invariant: %s\n", what);
  std::abort();
}

// What office.hpp promises of the mesh parts the renderer and Bullet consume.
void check_parts(const std::vector<world::MeshPart>& parts) {
  for (const auto& p : parts) {
    require(p.normals.size() == p.positions.size(), "one normal per position");
    require(p.indices.size() % 3 == 0 && !p.indices.empty(), "three indices per triangle, at least one triangle");
    for (auto i : p.indices) require(i < p.positions.size(), "indices within the part's positions");
    for (const auto& v : p.positions) require(v.allFinite(), "finite positions");
  }
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const fs::path& p, std::string_view bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out.flush()) throw std::runtime_error("fuzz: cannot write " + p.string());
}

// This process's scratch folder under the system's temporary folder, removed at exit.
class Scratch {
 public:
  Scratch() : dir_(fs::temp_directory_path() / ("officebot-fuzz-" + std::to_string(::getpid()))) {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  [[nodiscard]] const fs::path& dir() const { return dir_; }

 private:
  fs::path dir_;
};

const fs::path& scratch() {
  static const Scratch s;
  return s.dir();
}

// The `kind` (or `format`) scalar of a YAML map, or "" (the loader then says what is wrong).
std::string top_scalar(const YamlDoc& doc, const char* key) {
  const YAML::Node n = doc.root()[key];
  return n.IsDefined() && n.IsScalar() ? n.Scalar() : std::string();
}

// Stand-ins for the app's trial kinds and figure (they need the simulator and the renderer, which
// the fuzz build leaves out): they accept any params map, so that the shipped experiments that
// name them reach their variants, sweeps, tables and figures.
class StandInKind final : public lab::TrialKind {
 public:
  explicit StandInKind(std::string name) : name_(std::move(name)) {}
  std::string_view name() const override { return name_; }
  std::string_view description() const override { return "a stand-in of the app's kind (fuzzing)"; }
  void validate(const YamlDoc& doc, const YAML::Node& p, const lab::Experiment&) const override {
    if (!p.IsMap()) doc.fail(p, "params: expected a map");
  }
  lab::TrialResult run(const lab::Trial&, lab::WorkerContext*) const override {
    throw std::logic_error("a stand-in kind does not run");
  }

 private:
  std::string name_;
};

class StandInFigure final : public lab::FigureMaker {
 public:
  std::string_view type() const override { return "trajectory"; }
  void validate(const YamlDoc& doc, const YAML::Node& figure) const override {
    if (!figure.IsMap()) doc.fail(figure, "a figure: expected a map");
  }
  void make(const lab::FigureInput&, const fs::path&) const override {
    throw std::logic_error("a stand-in figure draws nothing");
  }
};

const lab::Registry& registry() {
  static const lab::Registry r = [] {
    lab::Registry out;
    lab::register_builtin_kinds(out);
    out.add_kind(std::make_unique<StandInKind>("delivery"));
    out.add_kind(std::make_unique<StandInKind>("tasks"));
    out.add_figure(std::make_unique<StandInFigure>());
    return out;
  }();
  return r;
}

}  // namespace

fs::path source_dir() { return OFFICEBOT_SOURCE_DIR; }

void office(std::string_view bytes) {
  const world::OfficeModel o = world::parse_office(std::string(bytes), "fuzz-office.yaml", source_dir() / "assets/office");
  check_parts(o.parts);
  require(!o.rooms.empty() && o.rooms.size() == o.doors.size(), "one door per room, at least one room");
  for (const auto& obj : o.objects) require(obj.part >= 0 && obj.part < static_cast<int>(o.parts.size()), "object parts");
}

void mesh(std::string_view bytes) {
  static const bool mtl = [] {
    fs::copy_file(source_dir() / "assets/office/office.mtl", scratch() / "office.mtl", fs::copy_options::overwrite_existing);
    return true;
  }();
  (void)mtl;
  const std::size_t first = bytes.find_first_not_of(" \t\r\n");
  const char* ext = bytes.substr(0, 4) == "glTF" ? ".glb" : first != std::string_view::npos && bytes[first] == '{' ? ".gltf" : ".obj";
  const fs::path file = scratch() / (std::string("mesh") + ext);
  write_text(file, bytes);
  check_parts(world::load_mesh_parts(file, 'z', 1.0));
}

void robot(std::string_view bytes) { (void)robot::parse_robot(std::string(bytes), "fuzz-robot.yaml"); }

void modules(std::string_view bytes) {
  const fs::path folder = source_dir() / "assets/networks";
  const std::string text(bytes);
  const std::string name = "fuzz-network.yaml";
  const std::string kind = top_scalar(YamlDoc::parse(text, name), "kind");
  if (kind == "module") {
    static const auto vocabulary = behaviour::load_vocabulary(folder / "propositions.yaml", folder / "primitives.yaml");
    (void)behaviour::parse_module(text, name, vocabulary, folder);
  } else if (kind == "propositions") {
    static const std::string primitives = read_text(folder / "primitives.yaml");
    (void)behaviour::parse_vocabulary(text, primitives, name, "primitives.yaml");
  } else if (kind == "primitives") {
    static const std::string propositions = read_text(folder / "propositions.yaml");
    (void)behaviour::parse_vocabulary(propositions, text, "propositions.yaml", name);
  } else {
    (void)behaviour::parse_module_set(text, name, folder);
  }
}

void library(std::string_view bytes) {
  const std::string text(bytes);
  const std::string name = "fuzz-planner.yaml";
  if (top_scalar(YamlDoc::parse(text, name), "format").rfind("officebot-planner/", 0) == 0) {
    (void)planner::PlannerSettings::parse(text, name);
  } else {
    const planner::BehaviourLibrary lib = planner::BehaviourLibrary::parse(text, name);
    // Every type expands (a `use` cycle would recurse without end).
    for (const auto& t : lib.types()) (void)lib.expand(t);
  }
}

void tasks(std::string_view bytes) {
  const planner::TaskFile tf = planner::TaskFile::parse(std::string(bytes), "fuzz-tasks.yaml");
  for (const auto& e : tf.timeline()) (void)planner::to_planner_event(e.event);
}

void experiment(std::string_view bytes) {
  // experiments/ copied once per process (the input is written into it), assets/ linked.
  static const fs::path file = [] {
    const fs::path root = scratch() / "tree";
    fs::create_directories(root);
    fs::copy(source_dir() / "experiments", root / "experiments", fs::copy_options::recursive);
    fs::create_directory_symlink(source_dir() / "assets", root / "assets");
    return root / "experiments/paper/fuzz-experiment.yaml";
  }();
  write_text(file, bytes);
  (void)lab::load_plan(file, registry());
}

const std::map<std::string, Target>& targets() {
  static const std::map<std::string, Target> all{{"office", office},   {"mesh", mesh},   {"robot", robot},
                                                 {"modules", modules}, {"library", library}, {"tasks", tasks},
                                                 {"experiment", experiment}};
  return all;
}

}  // namespace officebot::fuzz
