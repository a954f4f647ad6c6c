#include "officebot/sim/registry.hpp"

namespace officebot::sim {

Registry Registry::builtin() { return {PrimitiveRegistry::builtin(), perception::PropositionRegistry::builtin()}; }

behaviour::Catalog Registry::catalog() const {
  behaviour::Catalog c;
  primitives.declare(c);
  propositions.declare(c);
  return c;
}

}  // namespace officebot::sim
