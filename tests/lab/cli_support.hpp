#pragma once
// Running the officebot binary from the lab's command-line tests (tests/support/process.hpp).
#include "support/process.hpp"

namespace officebot::lab::test {

using officebot::test::officebot;
using officebot::test::Outcome;
using officebot::test::shell;

}  // namespace officebot::lab::test
