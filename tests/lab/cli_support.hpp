#pragma once
// Running the officebot binary from the lab's command-line tests.
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace officebot::lab::test {

struct Outcome {
  int code = -1;
  std::string output;  // stdout and stderr
};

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

inline Outcome officebot(const std::string& args) { return shell(std::string(OFFICEBOT_BIN) + " " + args); }

}  // namespace officebot::lab::test
