// One libFuzzer target: OFFICEBOT_FUZZ_TARGET (a function of inputs.hpp) on each input. A refusal
// (officebot::LoadError) is the expected answer to bad input; anything else is a finding.
// OFFICEBOT_FUZZ_VERBOSE=1 prints each refusal (for triage: `fuzz_office FILE`).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "inputs.hpp"
#include "officebot/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool verbose = std::getenv("OFFICEBOT_FUZZ_VERBOSE") != nullptr;
  try {
    officebot::fuzz::OFFICEBOT_FUZZ_TARGET(std::string_view(reinterpret_cast<const char*>(data), size));
    if (verbose) std::fprintf(stderr, "officebot fuzz: loaded\n");
  } catch (const officebot::LoadError& e) {
    if (verbose) std::fprintf(stderr, "officebot fuzz: refused: %s\n", e.what());
  }
  return 0;
}
