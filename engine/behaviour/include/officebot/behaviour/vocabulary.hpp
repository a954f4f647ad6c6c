#pragma once
/// \file What behaviour networks talk about: propositions (named environment conditions with a
/// truth value each step) and motor primitives (the actions behaviours drive, with parameters).
///
/// A module set declares one vocabulary (assets/networks/propositions.yaml and primitives.yaml);
/// every network of the set refers to propositions and primitives by index into it, so perception
/// fills one PropositionTable per step for all modules.
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace officebot::behaviour {

/// Index of a proposition in its vocabulary (declaration order).
using PropositionId = std::uint16_t;
/// A set of propositions (no duplicates, declaration order of the file that listed them).
using PropositionList = std::vector<PropositionId>;

/// How a derived proposition is computed from propositions declared before it.
enum class Derivation : std::uint8_t {
  None,    ///< observed: perception (or the planner) sets it
  Not,     ///< true when its one operand is false
  AllOf,   ///< true when every operand is true
  AnyOf,   ///< true when at least one operand is true
  NoneOf,  ///< true when no operand is true
};

/// A named environment condition.
struct Proposition {
  std::string name;                        ///< e.g. "door-seen"
  std::string source;                      ///< who computes it: camera, ir, light, gripper, odometry, planner, derived
  std::string doc;                         ///< what makes it true
  Derivation derivation = Derivation::None;
  PropositionList operands;                ///< for derived propositions; all declared earlier
};

class PropositionTable;

/// The proposition vocabulary of a module set: names, meanings and derivation rules.
class Propositions {
 public:
  /// Appends a proposition; its operands must already be declared. Throws std::invalid_argument
  /// on a duplicate name, a bad operand or a wrong operand count (the loader reports these with
  /// file and line before calling).
  PropositionId add(Proposition proposition);
  /// An observed, registered proposition with the values of its declared parameters
  /// (catalog.hpp), in declaration order.
  PropositionId add(Proposition proposition, std::vector<double> parameters);
  /// Those values (empty for the others).
  [[nodiscard]] std::span<const double> parameters(PropositionId id) const { return parameters_[id]; }

  [[nodiscard]] std::size_t size() const { return all_.size(); }
  [[nodiscard]] const Proposition& operator[](PropositionId id) const { return all_[id]; }
  [[nodiscard]] std::span<const Proposition> all() const { return all_; }
  [[nodiscard]] std::optional<PropositionId> find(std::string_view name) const;
  /// The id of `name`; throws std::out_of_range when it is not declared.
  [[nodiscard]] PropositionId id(std::string_view name) const;
  [[nodiscard]] const std::string& name(PropositionId id) const { return all_[id].name; }

  /// A table of this vocabulary's size, all false except `true_names` (derived ones computed).
  /// Throws std::out_of_range on an unknown name. For tests and tools, not for the step loop.
  [[nodiscard]] PropositionTable table(std::initializer_list<std::string_view> true_names = {}) const;
  /// Computes every derived proposition of `table` from the others, in declaration order.
  void derive(PropositionTable& table) const;

  /// Where the vocabulary was declared (a file name), used in loader messages.
  std::string origin;

 private:
  std::vector<Proposition> all_;
  std::vector<std::vector<double>> parameters_;  ///< per proposition (Propositions::parameters)
};

/// Truth values of a vocabulary's propositions at one step (indexed by PropositionId).
class PropositionTable {
 public:
  PropositionTable() = default;
  explicit PropositionTable(std::size_t size) : values_(size, 0) {}

  [[nodiscard]] bool operator[](PropositionId id) const { return values_[id] != 0; }
  void set(PropositionId id, bool value) { values_[id] = value ? 1 : 0; }
  /// All false; the size stays.
  void clear();
  [[nodiscard]] std::size_t size() const { return values_.size(); }
  [[nodiscard]] std::span<const std::uint8_t> values() const { return values_; }
  friend bool operator==(const PropositionTable&, const PropositionTable&) = default;

 private:
  std::vector<std::uint8_t> values_;
};

/// What a declared parameter's value is.
enum class ParameterType : std::uint8_t {
  Number,   ///< a real number in [min, max]
  Integer,  ///< a whole number in [min, max]
  Label,    ///< one of `labels`; the value held is its index
};

/// One declared parameter of a motor primitive or an observed proposition (BehaviorTree.CPP's
/// port: name, type, range, default, doc). Values are held as doubles, in declaration order.
struct Parameter {
  std::string name;                 ///< e.g. "speed"
  std::string unit;                 ///< e.g. "rad/s" (wheel angular speed), "m", "1" for a ratio
  std::string doc;
  double min = 0;                   ///< allowed range, inclusive
  double max = 0;
  std::optional<double> fallback;   ///< the value used when a behaviour does not give it ("default:" in YAML)
  /// For a symbolic parameter: its labels. A behaviour writes a label; the action holds its index.
  std::vector<std::string> labels;
  ParameterType type = ParameterType::Number;

  /// A number in [min, max]; `fallback` is the value used when none is given (nullopt: required).
  [[nodiscard]] static Parameter number(std::string name, std::string unit, double min, double max,
                                        std::optional<double> fallback, std::string doc);
  /// A whole number in [min, max].
  [[nodiscard]] static Parameter integer(std::string name, std::string unit, long min, long max,
                                         std::optional<long> fallback, std::string doc);
  /// One of `labels`; `fallback` names one of them (nullopt: required). Throws std::invalid_argument
  /// when it names none.
  [[nodiscard]] static Parameter label(std::string name, std::vector<std::string> labels,
                                       std::optional<std::string> fallback, std::string doc);
  /// "speed: number in [-10, 10] rad/s, default 5", for messages and listings.
  [[nodiscard]] std::string describe() const;
};
using PrimitiveParameter = Parameter;

/// A motor primitive the simulator implements (engine/sim, registered by name: catalog.hpp), as
/// behaviours name it.
struct Primitive {
  std::string name;                 ///< e.g. "follow_wall"
  std::string doc;
  std::vector<PrimitiveParameter> parameters;  ///< an Action holds one value per entry, in this order
  [[nodiscard]] std::optional<std::size_t> parameter(std::string_view name) const;
};

/// The primitive vocabulary of a module set.
class Primitives {
 public:
  /// Appends a primitive; throws std::invalid_argument on a duplicate name.
  std::size_t add(Primitive primitive);
  [[nodiscard]] std::size_t size() const { return all_.size(); }
  [[nodiscard]] const Primitive& operator[](std::size_t index) const { return all_[index]; }
  [[nodiscard]] std::span<const Primitive> all() const { return all_; }
  [[nodiscard]] std::optional<std::size_t> find(std::string_view name) const;

  /// Where the vocabulary was declared (a file name), used in loader messages.
  std::string origin;

 private:
  std::vector<Primitive> all_;
};

/// Everything a module set's networks may refer to.
struct Vocabulary {
  Propositions propositions;
  Primitives primitives;
};

}  // namespace officebot::behaviour
