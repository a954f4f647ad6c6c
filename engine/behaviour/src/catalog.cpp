#include "officebot/behaviour/catalog.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace officebot::behaviour {

namespace {

bool is_word(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.';
  });
}

std::string text(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}

void validate_parameters(const std::string& owner, const std::vector<Parameter>& parameters) {
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const Parameter& p = parameters[i];
    const std::string where = "parameter '" + p.name + "' of '" + owner + "'";
    if (!is_word(p.name)) throw std::invalid_argument("'" + p.name + "' is not a valid parameter name of '" + owner + "'");
    for (std::size_t j = 0; j < i; ++j) {
      if (parameters[j].name == p.name) throw std::invalid_argument("duplicate " + where);
    }
    if (p.type == ParameterType::Label) {
      if (p.labels.empty()) throw std::invalid_argument(where + " has no labels");
      if (p.min != 0 || p.max != static_cast<double>(p.labels.size() - 1)) {
        throw std::invalid_argument(where + ": a label parameter's range is its labels' indices");
      }
    } else if (!p.labels.empty()) {
      throw std::invalid_argument(where + " has labels but is not of type label");
    }
    if (!(p.min <= p.max)) throw std::invalid_argument(where + ": min " + text(p.min) + " exceeds max " + text(p.max));
    if (p.type == ParameterType::Integer && (p.min != std::round(p.min) || p.max != std::round(p.max))) {
      throw std::invalid_argument(where + ": an integer's range must be whole numbers");
    }
    if (p.fallback) {
      const double d = *p.fallback;
      if (!(d >= p.min && d <= p.max)) {
        throw std::invalid_argument(where + ": default " + text(d) + " is outside [" + text(p.min) + ", " + text(p.max) + "]");
      }
      if (p.type != ParameterType::Number && d != std::round(d)) throw std::invalid_argument(where + ": default is not whole");
    }
  }
}

// The engine's motor primitives (engine/sim/src/primitives.cpp implements each; docs/networks.md
// explains them). Speeds are wheel angular speeds in rad/s, as Webots' Khepera II motors take them
// (10 rad/s ≈ 75 mm/s with the 7.5 mm wheels; reference/khepera2.md). Signs: positive turns are
// counter-clockwise seen from above (to the robot's left).
std::vector<Primitive> make_primitives() {
  using P = Parameter;
  return {
      {"stop",
       "Both wheels at rest.",
       {}},
      {"forward",
       "Both wheels at the same speed (straight ahead; negative speed backs up).",
       {
           P::number("speed", "rad/s", -10, 10, 5,
                     "wheel speed"),
           P::number("centre", "rad/s per m", 0, 2000, 0,
                     "while a doorway's passage is latched: steer towards the middle between the posts the side IR sensors see, this many rad/s per metre off it (0: off)"),
       }},
      {"turn",
       "Spin on the spot (left wheel at -speed, right wheel at +speed), optionally while creeping forward or back.",
       {
           P::number("speed", "rad/s", -10, 10, 3,
                     "wheel speed; > 0 turns left (counter-clockwise)"),
           P::number("forward", "rad/s", -10, 10, 0,
                     "added to both wheels: < 0 backs away while turning"),
           P::label("towards", {"fixed", "open"}, "fixed",
                    "fixed: the sign of speed says the side; open: |speed| towards the side the IR sees less on when an obstacle ahead came into range"),
       }},
      {"follow_wall",
       "Keep a wall on one side at a set distance (read by that side's IR sensors) while moving on: the wheel speeds differ by gain times the distance error. With no wall in range, curve gently towards that side to find it again (for `lost` m after it was last in range; beside a doorway perception saw from the corridor, straight on across its gap).",
       {
           P::label("side", {"left", "right", "search"}, "right",
                    "which side the wall is kept on; search: the side perception chose for this target's search (right, or towards the wanted room's doorway when the robot has seen it before)"),
           P::number("distance", "m", 0.005, 0.1, 0.03,
                     "wanted gap between the body and the wall"),
           P::number("speed", "rad/s", 0, 10, 5,
                     "mean wheel speed"),
           P::number("gain", "rad/s per m", 0, 2000, 150,
                     "wheel speed difference per metre of error"),
           P::number("lost", "m", 0, 1000, 1000,
                     "no wall in range: curve towards the side only this far (odometry) after the wall was last in range, then straight on; beside a doorway seen from the corridor, straight on"),
       }},
      {"approach_bearing",
       "Steer to the bearing perception reports for a target (the wanted door's colour blob, the object, the brightest light, or the way out of the room the robot is in): the wheel speeds differ by gain times the bearing error, and the mean speed falls with cos(bearing) (the robot turns on the spot to a target beside or behind it). speed 0 turns on the spot to face it. Without a bearing (target out of view) turn on the spot towards the side it was last seen, at `speed` (or 2 rad/s when speed is 0).",
       {
           P::label("target", {"door", "object", "light", "exit", "open", "corridor"}, "door",
                    "whose bearing to steer to (exit: the door of the room the robot is in; open: away from what the IR sees, while stuck; corridor: the corridor's floor seen ahead through the doorway, while corridor-ahead holds)"),
           P::number("speed", "rad/s", 0, 10, 4,
                     "mean wheel speed"),
           P::number("gain", "rad/s per rad", 0, 100, 6,
                     "wheel speed difference per radian of bearing error"),
           P::number("centre", "rad/s per m", 0, 2000, 0,
                     "while a doorway's passage is latched: steer towards the middle between the posts the side IR sensors see, this many rad/s per metre off it (0: off)"),
       }},
      {"follow_light",
       "Phototaxis with the light sensors: the wheel speeds differ by gain times the normalised left-right difference of the light readings ((L - R) / (L + R), in [-1, 1]).",
       {
           P::number("speed", "rad/s", 0, 10, 4,
                     "mean wheel speed (0 turns on the spot towards the light)"),
           P::number("gain", "rad/s", 0, 20, 5,
                     "wheel speed difference at a full left-right imbalance"),
       }},
      {"arm_down",
       "Lower the gripper arm, fingers open; wheels stopped.",
       {}},
      {"arm_up",
       "Raise the gripper arm; wheels stopped.",
       {}},
      {"grip",
       "Close the fingers on what is between them, then raise the arm; wheels stopped.",
       {}},
      {"release",
       "Lower the arm, then open the fingers; wheels stopped.",
       {}},
  };
}

// The engine's observed propositions (engine/perception/src/propositions.cpp computes each).
// "Wanted", "target" and "goal room" are relative to the parameters the active task module was
// bound with (e.g. go-to-room room: 2).
std::vector<PropositionDeclaration> make_propositions() {
  return {
      {"door-seen", "camera",
       "the wanted door's colour is visible in the camera image",
       {}},
      {"door-centred", "camera",
       "the wanted door's colour blob is near the image centre (bearing within a tolerance)",
       {}},
      {"door-near", "camera",
       "the wanted door is close: its blob is large, or the front IR sees its posts",
       {}},
      {"door-closed", "camera",
       "the wanted door is closed (black panel where its colour was expected); read by the planner",
       {}},
      {"door-passed", "odometry",
       "the robot has just crossed the wanted doorway",
       {}},
      {"in-corridor", "camera",
       "the robot is in the corridor (corridor floor colour below the camera)",
       {}},
      {"in-room", "camera",
       "the robot is inside the wanted room (its floor colour below the camera)",
       {}},
      {"at-goal-room", "camera",
       "in the wanted room and clear of its doorway: the go-to-room sub-goal is reached",
       {}},
      {"light-seen", "light",
       "some light sensor reads above the ambient level",
       {}},
      {"light-ahead", "light",
       "the front light sensors read the most",
       {}},
      {"under-light", "light",
       "light readings above the 'under the lamp' level",
       {}},
      {"object-near", "gripper",
       "an object is within reach of the gripper (front IR or presence sensor)",
       {}},
      {"object-held", "gripper",
       "the gripper holds an object (presence sensor between closed fingers)",
       {}},
      {"arm-down", "gripper",
       "the gripper arm is lowered",
       {}},
      {"object-handled", "planner",
       "find-objects sub-goal reached: fetch: the object is held; deliver: it was released under the light",
       {}},
      {"obstacle-front", "ir",
       "front IR sensors (2, 3) read an obstacle within the danger distance",
       {}},
      {"obstacle-left", "ir",
       "left IR sensors (0, 1) read an obstacle within the danger distance",
       {}},
      {"obstacle-right", "ir",
       "right IR sensors (4, 5) read an obstacle within the danger distance",
       {}},
      {"wall-left", "ir",
       "a wall is in following range on the left (sensor 0), not dangerously close",
       {}},
      {"wall-right", "ir",
       "a wall is in following range on the right (sensor 5), not dangerously close",
       {}},
      {"corridor-ahead", "camera",
       "in a room that is not the wanted one, the floor ahead is mostly the corridor's (seen through the doorway) and the front IR sees nothing near: the way out lies straight ahead",
       {}},
      {"person-ahead", "camera",
       "the IR senses an obstacle near while the camera shows a person close by (the people's colour, a blob at least person_ahead_width wide): a person, who steps aside when waited for",
       {}},
      {"stuck", "odometry",
       "going to a room, the odometry has hardly moved for a while (pinned, rocking between behaviours): escape towards the most open side",
       {}},
  };
}

}  // namespace

Parameter Parameter::number(std::string name, std::string unit, double min, double max, std::optional<double> fallback,
                            std::string doc) {
  Parameter p;
  p.name = std::move(name);
  p.unit = std::move(unit);
  p.doc = std::move(doc);
  p.min = min;
  p.max = max;
  p.fallback = fallback;
  p.type = ParameterType::Number;
  return p;
}

Parameter Parameter::integer(std::string name, std::string unit, long min, long max, std::optional<long> fallback,
                             std::string doc) {
  Parameter p = number(std::move(name), std::move(unit), static_cast<double>(min), static_cast<double>(max),
                       fallback ? std::optional<double>(static_cast<double>(*fallback)) : std::nullopt, std::move(doc));
  p.type = ParameterType::Integer;
  return p;
}

Parameter Parameter::label(std::string name, std::vector<std::string> labels, std::optional<std::string> fallback,
                           std::string doc) {
  Parameter p;
  p.name = std::move(name);
  p.doc = std::move(doc);
  p.labels = std::move(labels);
  p.min = 0;
  p.max = p.labels.empty() ? 0 : static_cast<double>(p.labels.size() - 1);
  p.type = ParameterType::Label;
  if (fallback) {
    const auto it = std::find(p.labels.begin(), p.labels.end(), *fallback);
    if (it == p.labels.end()) {
      throw std::invalid_argument("default '" + *fallback + "' of parameter '" + p.name + "' is not one of: " +
                                  join_names(p.labels));
    }
    p.fallback = static_cast<double>(it - p.labels.begin());
  }
  return p;
}

std::string Parameter::describe() const {
  std::string s = name + ": ";
  switch (type) {
    case ParameterType::Label:
      s += "one of " + join_names(labels);
      if (fallback) s += ", default " + labels[static_cast<std::size_t>(*fallback)];
      return s;
    case ParameterType::Integer: s += "integer"; break;
    case ParameterType::Number: s += "number"; break;
  }
  s += " in [" + text(min) + ", " + text(max) + "]";
  if (!unit.empty()) s += " " + unit;
  if (fallback) s += ", default " + text(*fallback);
  return s;
}

void validate(const Primitive& declaration) {
  if (!is_word(declaration.name)) throw std::invalid_argument("'" + declaration.name + "' is not a valid primitive name");
  validate_parameters(declaration.name, declaration.parameters);
}

void validate(const PropositionDeclaration& declaration) {
  if (!is_word(declaration.name)) {
    throw std::invalid_argument("'" + declaration.name + "' is not a valid proposition name");
  }
  validate_parameters(declaration.name, declaration.parameters);
}

void Catalog::add(Primitive declaration) {
  validate(declaration);
  if (primitives_.contains(declaration.name)) {
    throw std::invalid_argument("motor primitive '" + declaration.name + "' is registered twice");
  }
  std::string name = declaration.name;
  primitives_.emplace(std::move(name), std::move(declaration));
}

void Catalog::add(PropositionDeclaration declaration) {
  validate(declaration);
  if (propositions_.contains(declaration.name)) {
    throw std::invalid_argument("observed proposition '" + declaration.name + "' is registered twice");
  }
  std::string name = declaration.name;
  propositions_.emplace(std::move(name), std::move(declaration));
}

const Primitive* Catalog::primitive(std::string_view name) const {
  const auto it = primitives_.find(name);
  return it == primitives_.end() ? nullptr : &it->second;
}

const PropositionDeclaration* Catalog::proposition(std::string_view name) const {
  const auto it = propositions_.find(name);
  return it == propositions_.end() ? nullptr : &it->second;
}

std::vector<std::string> Catalog::primitive_names() const {
  std::vector<std::string> out;
  for (const auto& [name, _] : primitives_) out.push_back(name);
  return out;
}

std::vector<std::string> Catalog::proposition_names() const {
  std::vector<std::string> out;
  for (const auto& [name, _] : propositions_) out.push_back(name);
  return out;
}

const Catalog& Catalog::builtin() {
  static const Catalog catalog = [] {
    Catalog c;
    for (const Primitive& p : builtin_primitives()) c.add(p);
    for (const PropositionDeclaration& p : builtin_propositions()) c.add(p);
    return c;
  }();
  return catalog;
}

const std::vector<Primitive>& builtin_primitives() {
  static const std::vector<Primitive> all = make_primitives();
  return all;
}

const std::vector<PropositionDeclaration>& builtin_propositions() {
  static const std::vector<PropositionDeclaration> all = make_propositions();
  return all;
}

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

}  // namespace officebot::behaviour
