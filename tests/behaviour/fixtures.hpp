#pragma once
// Tiny vocabularies and modules written inline (MuJoCo-style), shared by the behaviour tests.
#include <filesystem>
#include <memory>
#include <string>

#include "officebot/behaviour/loader.hpp"

namespace officebot::behaviour::test {

inline std::filesystem::path networks_dir() { return std::filesystem::path(OFFICEBOT_SOURCE_DIR) / "assets" / "networks"; }

/// Propositions p, q, r, s, g, h (observed) and not-p (derived); one primitive `act` with a
/// numeric `x` in [0, 10] (default 1) and a labelled `side`.
inline const char* kTinyPropositions = R"(format: officebot-network/1
kind: propositions
propositions:
  - {name: p}
  - {name: q}
  - {name: r}
  - {name: s}
  - {name: g}
  - {name: h}
  - {name: not-p, derived: {not: p}}
)";

inline const char* kTinyPrimitives = R"(format: officebot-network/1
kind: primitives
primitives:
  - name: act
    parameters:
      - {name: x, unit: "1", min: 0, max: 10, default: 1}
      - {name: side, values: [left, right], default: left}
  - name: idle
)";

inline std::shared_ptr<const Vocabulary> tiny_vocabulary() {
  return parse_vocabulary(kTinyPropositions, kTinyPrimitives, "tiny-propositions.yaml", "tiny-primitives.yaml");
}

inline std::shared_ptr<const Vocabulary> shipped_vocabulary() {
  return load_vocabulary(networks_dir() / "propositions.yaml", networks_dir() / "primitives.yaml");
}

}  // namespace officebot::behaviour::test
