#include "officebot/behaviour/vocabulary.hpp"

#include <algorithm>
#include <stdexcept>

namespace officebot::behaviour {

PropositionId Propositions::add(Proposition proposition) {
  if (find(proposition.name)) throw std::invalid_argument("duplicate proposition '" + proposition.name + "'");
  if (all_.size() >= 0xFFFF) throw std::invalid_argument("too many propositions (at most 65535)");
  for (PropositionId op : proposition.operands) {
    if (op >= all_.size()) {
      throw std::invalid_argument("proposition '" + proposition.name + "' is derived from an undeclared proposition");
    }
  }
  const std::size_t n = proposition.operands.size();
  switch (proposition.derivation) {
    case Derivation::None:
      if (n != 0) throw std::invalid_argument("observed proposition '" + proposition.name + "' has operands");
      break;
    case Derivation::Not:
      if (n != 1) throw std::invalid_argument("'not' takes exactly one proposition ('" + proposition.name + "')");
      break;
    default:
      if (n == 0) throw std::invalid_argument("derived proposition '" + proposition.name + "' has no operands");
      break;
  }
  all_.push_back(std::move(proposition));
  parameters_.emplace_back();
  return static_cast<PropositionId>(all_.size() - 1);
}

PropositionId Propositions::add(Proposition proposition, std::vector<double> parameters) {
  if (proposition.derivation != Derivation::None && !parameters.empty()) {
    throw std::invalid_argument("derived proposition '" + proposition.name + "' takes no parameters");
  }
  const PropositionId id = add(std::move(proposition));
  parameters_[id] = std::move(parameters);
  return id;
}

std::optional<PropositionId> Propositions::find(std::string_view name) const {
  for (std::size_t i = 0; i < all_.size(); ++i) {
    if (all_[i].name == name) return static_cast<PropositionId>(i);
  }
  return std::nullopt;
}

PropositionId Propositions::id(std::string_view name) const {
  if (auto found = find(name)) return *found;
  throw std::out_of_range("unknown proposition '" + std::string(name) + "'");
}

PropositionTable Propositions::table(std::initializer_list<std::string_view> true_names) const {
  PropositionTable t(size());
  for (auto name : true_names) t.set(id(name), true);
  derive(t);
  return t;
}

void Propositions::derive(PropositionTable& table) const {
  for (std::size_t i = 0; i < all_.size(); ++i) {
    const Proposition& p = all_[i];
    if (p.derivation == Derivation::None) continue;
    const auto id_i = static_cast<PropositionId>(i);
    const auto is_true = [&](PropositionId op) { return table[op]; };
    switch (p.derivation) {
      case Derivation::Not: table.set(id_i, !table[p.operands.front()]); break;
      case Derivation::AllOf: table.set(id_i, std::all_of(p.operands.begin(), p.operands.end(), is_true)); break;
      case Derivation::AnyOf: table.set(id_i, std::any_of(p.operands.begin(), p.operands.end(), is_true)); break;
      case Derivation::NoneOf: table.set(id_i, std::none_of(p.operands.begin(), p.operands.end(), is_true)); break;
      case Derivation::None: break;
    }
  }
}

void PropositionTable::clear() { std::fill(values_.begin(), values_.end(), std::uint8_t{0}); }

std::optional<std::size_t> Primitive::parameter(std::string_view parameter_name) const {
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    if (parameters[i].name == parameter_name) return i;
  }
  return std::nullopt;
}

std::size_t Primitives::add(Primitive primitive) {
  if (find(primitive.name)) throw std::invalid_argument("duplicate primitive '" + primitive.name + "'");
  all_.push_back(std::move(primitive));
  return all_.size() - 1;
}

std::optional<std::size_t> Primitives::find(std::string_view name) const {
  for (std::size_t i = 0; i < all_.size(); ++i) {
    if (all_[i].name == name) return i;
  }
  return std::nullopt;
}

}  // namespace officebot::behaviour
