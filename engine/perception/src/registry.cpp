#include "officebot/perception/registry.hpp"

#include <stdexcept>

namespace officebot::perception {

const PropositionRegistry& PropositionRegistry::builtin() {
  static const PropositionRegistry registry = [] {
    PropositionRegistry r;
    register_builtin_propositions(r);
    return r;
  }();
  return registry;
}

void register_builtin_propositions(PropositionRegistry& registry) {
  const auto& declarations = behaviour::builtin_propositions();
  if (declarations.size() != kFactNames.size()) {
    throw std::logic_error("the built-in proposition declarations and the Perceiver's facts differ in number");
  }
  for (const auto& d : declarations) {
    std::size_t k = 0;
    while (k < kFactNames.size() && d.name != kFactNames[k]) ++k;
    if (k == kFactNames.size()) throw std::logic_error("the Perceiver finds no fact for proposition '" + d.name + "'");
    const auto fact = static_cast<Fact>(k);
    registry.add(d, [fact](const PropositionCall& c) { return c.facts[fact]; });
  }
}

}  // namespace officebot::perception
