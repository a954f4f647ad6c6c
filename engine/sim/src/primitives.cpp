#include "officebot/sim/primitives.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace officebot::sim {

void MotorCommand::apply(robot::Robot& robot) const {
  robot.set_wheels(left, right);
  if (grip_closed && *grip_closed) robot.set_grip(true);
  if (arm_down) robot.set_arm(*arm_down);
  if (grip_closed && !*grip_closed) robot.set_grip(false);
}

const PrimitiveRegistry& PrimitiveRegistry::builtin() {
  static const PrimitiveRegistry registry = [] {
    PrimitiveRegistry r;
    register_builtin_primitives(r);
    return r;
  }();
  return registry;
}

MotorPrimitives::MotorPrimitives(const behaviour::Primitives& vocabulary, const robot::RobotModel& robot)
    : MotorPrimitives(vocabulary, robot, PrimitiveRegistry::builtin()) {}

MotorPrimitives::MotorPrimitives(const behaviour::Primitives& vocabulary, const robot::RobotModel& robot,
                                 const PrimitiveRegistry& registry)
    : robot_(robot) {
  for (const auto& p : vocabulary.all()) {
    const PrimitiveRegistry::Entry* entry = registry.find(p.name);
    if (entry == nullptr) {
      throw std::invalid_argument("the simulator implements no motor primitive '" + p.name + "' (declared in " +
                                  vocabulary.origin + "; registered: " + behaviour::join_names(registry.names()) + ")");
    }
    const auto& want = entry->declaration.parameters;
    bool same = want.size() == p.parameters.size();
    for (std::size_t i = 0; same && i < want.size(); ++i) same = p.parameters[i].name == want[i].name;
    if (!same) {
      std::vector<std::string> names;
      for (const auto& w : want) names.push_back(w.name);
      throw std::invalid_argument("motor primitive '" + p.name + "' must have the parameters [" +
                                  behaviour::join_names(names) + "] in this order");
    }
    laws_.push_back(entry->implementation);
  }
}

double MotorPrimitives::ir_distance(double reading) const {
  const auto& t = robot_.ir_table;  // distance ascending, value descending
  if (reading <= 0 || t.empty()) return std::numeric_limits<double>::infinity();
  if (reading >= t.front().second) return t.front().first;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (reading >= t[i].second) {
      const double f = (reading - t[i].second) / (t[i - 1].second - t[i].second);
      return t[i].first + f * (t[i - 1].first - t[i].first);
    }
  }
  return t.back().first;
}

MotorCommand MotorPrimitives::execute(const behaviour::Action* action, const PrimitiveInput& in) const {
  if (action == nullptr || action->delegates() || action->primitive >= laws_.size()) return {};
  return laws_[action->primitive](PrimitiveCall{action->parameters, in, *this});
}

// The gap between the body and what the side (±90°) and diagonal (±45°) sensors of one side see,
// perpendicular to the heading (m; infinity when neither sees anything).
double MotorPrimitives::side_gap(bool right, const PrimitiveInput& in) const {
  double gap = std::numeric_limits<double>::infinity();
  for (int i : {right ? 5 : 0, right ? 4 : 1}) {
    const double d = ir_distance(in.ir[i]);
    if (!std::isfinite(d)) continue;
    const auto& m = robot_.sensors[i];
    gap = std::min(gap, d * std::abs(std::sin(m.heading)) + std::abs(m.position.y()) - robot_.radius);
  }
  return gap;
}

// While a doorway's passage is latched: the turn (rad/s, positive left) that keeps the body midway
// between the posts the side IR sensors see, `centre` rad/s per metre off the middle; with a post
// on one side only, away from it when it is nearer than kPostClearance. Bounded to 40 % of the
// speed (and at least 1 rad/s), like the wall follower. The doorway's width is not assumed: the
// middle is where both gaps are equal, whatever the office.
double MotorPrimitives::centring(double centre, double speed, const PrimitiveInput& in) const {
  constexpr double kPostClearance = 0.02;  // m
  if (centre <= 0 || !in.percept.passing) return 0;
  const double left = side_gap(false, in), right = side_gap(true, in);
  double error = 0;  // m: positive, more room on the left
  if (std::isfinite(left) && std::isfinite(right)) {
    error = 0.5 * (left - right);
  } else if (std::isfinite(left)) {
    error = std::min(0.0, left - kPostClearance);
  } else if (std::isfinite(right)) {
    error = std::max(0.0, kPostClearance - right);
  }
  const double bound = std::max(1.0, 0.4 * std::abs(speed));
  return std::clamp(centre * error, -bound, bound);
}

namespace {

// Keep the body `distance` from the wall on `side`: the gap is the smaller of the side (±90°)
// and diagonal (±45°) sensors' perpendicular readings; the wheels differ by gain · error.
MotorCommand follow_wall(const PrimitiveCall& c) {
  const PrimitiveInput& in = c.in;
  const auto& parameters = c.parameters;
  // side: 0 left, 1 right, 2 search (the side perception chose for this target's search).
  const long side_label = std::lround(parameters[0]);
  const bool right = side_label == 1 || (side_label == 2 && in.percept.search_side < 0);
  const double want = parameters[1], speed = parameters[2], gain = parameters[3], lost = parameters[4];
  const std::size_t side = right ? 1 : 0;
  const double gap = c.motors.side_gap(right, in);
  // Positive: steer towards the wall side.
  double towards = 0;
  if (std::isfinite(gap)) {
    // Bounded to 40 % of the speed: a gap that opens (a doorway) must not swing the robot into it.
    towards = std::clamp(gain * (gap - want), -0.4 * speed, 0.4 * speed);
  } else if (!in.percept.doorway_beside[side] && in.percept.wall_since[side] <= lost) {
    // No wall in range: curve gently towards that side to find it. Not beside a doorway
    // perception has seen from the corridor: its gap is crossed straight on, as if it were wall
    // (the search follows the corridor's walls, not into every room on the way). Not once the wall
    // was lost more than `lost` m ago (in the middle of a wide corridor the curve closed into a
    // circle that reached no wall): straight on, until a wall comes in range.
    towards = 0.3 * speed;
  }
  const double sign = right ? 1.0 : -1.0;  // turning right: left wheel faster
  // A doorway perception saw from the corridor straight ahead while a wall is followed (a
  // corridor's end with a door in it, met along a side wall): turned from on the spot, away from
  // the followed side, as the end wall would be. Crossing the corridor (no wall on the side) it
  // is not: that is how the robot meets doors opposite the one it came out of.
  if (in.percept.doorway_ahead && std::isfinite(gap)) return {-sign * 0.5 * speed, sign * 0.5 * speed, {}, {}};
  return {speed + sign * towards, speed - sign * towards, {}, {}};
}

// Steer to a bearing: turn = gain · bearing (bounded), mean speed · max(0, cos bearing).
MotorCommand approach(const PrimitiveCall& c) {
  const PrimitiveInput& in = c.in;
  const int target = static_cast<int>(std::lround(c.parameters[0]));
  const double speed = c.parameters[1], gain = c.parameters[2];
  const perception::Percept& pc = in.percept;
  std::optional<double> bearing;
  int side = 1;
  switch (target) {
    case 0: bearing = pc.door; side = pc.door_side; break;
    case 1: bearing = pc.object; side = pc.object_side; break;
    case 2: bearing = pc.light; side = pc.light_side; break;
    case 3: bearing = pc.exit; side = pc.exit_side; break;
    case 5: bearing = pc.corridor; side = pc.exit_side; break;
    default: bearing = pc.open; break;
  }
  if (!bearing) {
    const double v = speed > 0 ? speed : 2.0;
    return {-side * v, side * v, {}, {}};
  }
  const double forward = speed * std::max(0.0, std::cos(*bearing));
  const double turn =
      std::clamp(gain * *bearing + c.motors.centring(c.parameters[3], forward, in), -c.motors.max_turn, c.motors.max_turn);
  return {forward - turn, forward + turn, {}, {}};
}

// Phototaxis: the wheels differ by gain · (L − R)/(L + R) of the left and right light readings
// above ambient; the mean speed falls with cos of the light's bearing (turn first when it is behind).
MotorCommand follow_light(const PrimitiveCall& c) {
  const PrimitiveInput& in = c.in;
  const robot::RobotModel& model = c.motors.robot();
  const double speed = c.parameters[0], gain = c.parameters[1];
  double left = 0, right = 0;
  for (int i = 0; i < robot::kSensorCount; ++i) {
    const double v = std::max(0.0, in.light[i] - model.light_ambient);
    const double h = std::remainder(model.sensors[i].heading, 2 * std::numbers::pi);
    (h > 0 ? left : right) += v;
  }
  const double total = left + right;
  double diff = total > 0 ? gain * (left - right) / total : gain;
  // A dark lamp seen by the camera: the readings are flat, steer by its bearing (full gain at 45°).
  if (in.percept.light_by_camera && in.percept.light) {
    diff = gain * std::clamp(*in.percept.light / (0.25 * std::numbers::pi), -1.0, 1.0);
  }
  // Behind the robot the two sides read alike: turn at full gain towards the bearing's side.
  if (in.percept.light && std::abs(*in.percept.light) > 0.5 * std::numbers::pi) {
    diff = *in.percept.light >= 0 ? gain : -gain;
  }
  const double forward = in.percept.light ? speed * std::max(0.0, std::cos(*in.percept.light)) : 0.0;
  return {forward - diff, forward + diff, {}, {}};
}

MotorCommand stop(const PrimitiveCall&) { return {}; }

MotorCommand forward(const PrimitiveCall& c) {
  const auto& p = c.parameters;
  const double turn = c.motors.centring(p[1], p[0], c.in);
  return {p[0] - turn, p[0] + turn, {}, {}};
}

// towards open: the turn's sign is the side perception says is open (Percept::open_side).
MotorCommand turn(const PrimitiveCall& c) {
  const auto& p = c.parameters;
  const double speed = p[2] > 0.5 ? std::abs(p[0]) * c.in.percept.open_side : p[0];
  return {p[1] - speed, p[1] + speed, {}, {}};
}

MotorCommand arm_down(const PrimitiveCall&) { return {0, 0, true, false}; }
MotorCommand arm_up(const PrimitiveCall&) { return {0, 0, false, {}}; }
MotorCommand grip(const PrimitiveCall&) { return {0, 0, false, true}; }
MotorCommand release(const PrimitiveCall&) { return {0, 0, true, false}; }

struct BuiltinLaw {
  const char* name;
  MotorCommand (*law)(const PrimitiveCall&);
};

// The law of each built-in primitive (its declaration: behaviour::builtin_primitives()).
constexpr BuiltinLaw kLaws[] = {
    {"stop", stop},         {"forward", forward},       {"turn", turn}, {"follow_wall", follow_wall},
    {"approach_bearing", approach}, {"follow_light", follow_light}, {"arm_down", arm_down}, {"arm_up", arm_up},
    {"grip", grip},         {"release", release},
};

}  // namespace

void register_builtin_primitives(PrimitiveRegistry& registry) {
  const auto& declarations = behaviour::builtin_primitives();
  if (declarations.size() != std::size(kLaws)) {
    throw std::logic_error("the built-in primitive declarations and control laws differ in number");
  }
  for (const auto& d : declarations) {
    const auto* it = std::find_if(std::begin(kLaws), std::end(kLaws), [&](const BuiltinLaw& l) { return d.name == l.name; });
    if (it == std::end(kLaws)) throw std::logic_error("no control law for the built-in primitive '" + d.name + "'");
    registry.add(d, it->law);
  }
}

}  // namespace officebot::sim
