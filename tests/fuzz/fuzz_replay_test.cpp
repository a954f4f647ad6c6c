// The inputs fuzzing found (tests/data/fuzz/<target>/<case>), replayed through the same loader call
// as their fuzz target (tests/fuzz/inputs.hpp): each must now be refused with officebot::LoadError
// at the line and column, and with the message, that tests/data/fuzz/cases.yaml gives it (or load,
// when the case says `loads: true`). docs/reliability.md, "Fuzzing", says what each one was.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "inputs.hpp"
#include "officebot/core/error.hpp"
#include "officebot/core/yaml.hpp"

namespace officebot::fuzz {
namespace {

namespace fs = std::filesystem;

fs::path cases_dir() { return source_dir() / "tests/data/fuzz"; }

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Case {
  std::string target, file, at, message;
  bool loads = false;
};

std::vector<Case> catalogue() {
  const YamlDoc doc = YamlDoc::load(cases_dir() / "cases.yaml");
  std::vector<Case> out;
  for (const auto& c : doc.child(doc.root(), "cases")) {
    doc.expect_map(c, {"target", "file", "at", "message", "loads"});
    out.push_back({doc.string(c, "target"), doc.string(c, "file"), doc.string_or(c, "at", ""), doc.string_or(c, "message", ""),
                   doc.boolean_or(c, "loads", false)});
  }
  return out;
}

TEST(FuzzReplay, EveryCaseFileIsCataloguedAndEveryCatalogueCaseExists) {
  std::set<std::string> files, listed;
  for (const auto& [name, target] : targets()) {
    if (!fs::is_directory(cases_dir() / name)) continue;
    for (const auto& f : fs::directory_iterator(cases_dir() / name)) files.insert(name + "/" + f.path().filename().string());
  }
  for (const auto& c : catalogue()) {
    EXPECT_TRUE(targets().contains(c.target)) << "unknown target '" << c.target << "' in cases.yaml";
    EXPECT_TRUE(listed.insert(c.target + "/" + c.file).second) << c.target << "/" << c.file << " is listed twice";
  }
  // A replay over nothing would pass silently: the cases found so far are all there.
  EXPECT_GE(files.size(), 1u);
  EXPECT_EQ(files, listed);
}

TEST(FuzzReplay, EveryCaseIsRefusedAtItsPlaceWithItsMessage) {
  const auto cases = catalogue();
  ASSERT_FALSE(cases.empty());
  for (const auto& c : cases) {
    SCOPED_TRACE(c.target + "/" + c.file);
    const std::string bytes = read_bytes(cases_dir() / c.target / c.file);
    ASSERT_FALSE(bytes.empty());
    const Target target = targets().at(c.target);
    if (c.loads) {
      EXPECT_NO_THROW(target(bytes));
      continue;
    }
    try {
      target(bytes);
      ADD_FAILURE() << "loaded; expected a LoadError: " << c.message;
    } catch (const LoadError& e) {
      if (!c.at.empty()) {
        EXPECT_EQ(std::to_string(e.mark().line) + ":" + std::to_string(e.mark().column), c.at) << e.what();
      }
      EXPECT_NE(e.message().find(c.message), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace officebot::fuzz
