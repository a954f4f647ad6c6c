#pragma once
// Running commands and the officebot binary (OFFICEBOT_BIN, defined per test target) from tests.
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace officebot::test {

struct Outcome {
  int code = -1;
  std::string output;  // stdout and stderr
};

/// `cmd` through the shell, stderr joined to stdout.
inline Outcome shell(const std::string& cmd) {
  Outcome r;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p) != nullptr) r.output += buf;
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

#ifdef OFFICEBOT_BIN
/// `officebot ARGS` as a user runs it.
inline Outcome officebot(const std::string& args) { return shell(std::string(OFFICEBOT_BIN) + " " + args); }
#endif

}  // namespace officebot::test
