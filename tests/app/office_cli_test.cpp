// Tests app/cmd_office.cpp and the `office: {corridor, rooms, seed}` trial parameter
// (engine/trials/src/office_param.cpp): run as a user would, through the officebot binary.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "officebot/lab/files.hpp"
#include "officebot/perception/doors.hpp"
#include "officebot/render/png.hpp"
#include "officebot/world/generate.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace officebot::app {
namespace {

namespace fs = std::filesystem;
using officebot::test::officebot;
using officebot::test::Outcome;

TEST(OfficeCli, GenerateWritesAnOfficeEveryOfficeOptionReads) {
  const fs::path dir = test::scratch("office_cli_generate");
  const Outcome r = officebot("office generate --rooms 5 --corridor L --seed 3 --out " + (dir / "L").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("L corridor, 5 rooms, seed 3"), std::string::npos) << r.output;
  const world::OfficeModel office = world::load_office(dir / "L/office.yaml");
  ASSERT_EQ(office.rooms.size(), 5u);
  // The files are the engine's for the same spec, byte for byte.
  world::generate_office({5, world::CorridorShape::L, 3}, dir / "engine");
  for (const char* f : {"office.yaml", "office.obj", "office.mtl"}) {
    EXPECT_EQ(test::read_file(dir / "L" / f), test::read_file(dir / "engine" / f)) << f;
  }
  // No staging folder left beside it.
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 2);

  // render --top-down: the door frames are drawn in their rooms' colours.
  const fs::path png = dir / "top.png";
  const Outcome rr = officebot("render --top-down --office " + (dir / "L/office.yaml").string() + " --out " + png.string());
  ASSERT_EQ(rr.code, 0) << rr.output;
  const Image image = render::read_png(png);
  ASSERT_GT(image.width, 300);
  for (const auto& room : office.rooms) {
    double hue = 0, s = 0, v = 0;
    perception::rgb_to_hsv(room.colour.r, room.colour.g, room.colour.b, hue, s, v);
    int pixels = 0;
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) {
        const std::uint8_t* p = image.at(x, y);
        double h = 0, ps = 0, pv = 0;
        perception::rgb_to_hsv(p[0] / 255.0, p[1] / 255.0, p[2] / 255.0, h, ps, pv);
        const double d = std::min(std::abs(h - hue), 360 - std::abs(h - hue));
        pixels += ps > 0.6 && pv > 0.3 && d < 15;
      }
    }
    // A doorway 0.14 m wide by a 0.03 m frame is at least ~100 pixels at the figure's scale.
    EXPECT_GT(pixels, 100) << "room " << room.id;
  }
  // An episode runs from the named start "corridor".
  const Outcome e = officebot("episode --office " + (dir / "L/office.yaml").string() + " --from 2 --to 4 --max-steps 40 --out " +
                              (dir / "episode").string());
  ASSERT_EQ(e.code, 0) << e.output;
  EXPECT_NE(e.output.find("in 40 steps"), std::string::npos) << e.output;
}

TEST(OfficeCli, BadArgumentsExitTwoSayingWhatWasExpected) {
  const fs::path dir = test::scratch("office_cli_bad");
  struct Bad {
    std::string args, says;
  };
  for (const Bad& b : {Bad{"--rooms 9 --corridor L", "--rooms"}, Bad{"--rooms 5 --corridor Z", "expected straight, L, T or U"},
                       Bad{"--rooms 3 --corridor U", "a U corridor holds 4 to 8 rooms, not 3"},
                       Bad{"--rooms 8 --corridor straight", "a straight corridor holds 3 to 6 rooms, not 8"},
                       Bad{"--rooms five --corridor L", "--rooms"}}) {
    const Outcome r = officebot("office generate " + b.args + " --out " + (dir / "x").string());
    EXPECT_EQ(r.code, 2) << b.args << ": " << r.output;
    EXPECT_NE(r.output.find(b.says), std::string::npos) << b.args << ": " << r.output;
    EXPECT_FALSE(fs::exists(dir / "x")) << b.args;
  }
  test::write_file(dir / "file", "x");
  const Outcome r = officebot("office generate --rooms 4 --corridor T --out " + (dir / "file").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("is not a folder"), std::string::npos) << r.output;
}

TEST(OfficeCli, ExperimentsNameGeneratedOfficesInParamsVariantsAndSweeps) {
  const fs::path dir = test::scratch("office_cli_lab");
  const fs::path file = test::source_dir() / "tests/data/lab/generated.yaml";
  const Outcome v = officebot("validate " + file.string());
  ASSERT_EQ(v.code, 0) << v.output;
  EXPECT_NE(v.output.find("4 variant(s) x 2 repetition(s)"), std::string::npos) << v.output;
  EXPECT_NE(v.output.find("t-office@office.seed=4"), std::string::npos) << v.output;

  const Outcome r = officebot("run " + file.string() + " --jobs 2 --quiet --out " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json results = nlohmann::json::parse(test::read_file(dir / "out/results.json"));
  ASSERT_EQ(results.at("trials").size(), 8u);
  // Each trial ran in the office its params name: path.json's office hash is that of the office
  // `office generate` writes for the same parameters (another process, the same bytes).
  for (const auto& t : results.at("trials")) {
    const nlohmann::json& o = t.at("params").at("office");
    const std::string key = o.at("corridor").get<std::string>() + "-5-" + std::to_string(o.at("seed").get<int>());
    const world::OfficeSpec spec{o.at("corridor") == "L" ? 5 : 4, *world::parse_corridor_shape(o.at("corridor").get<std::string>()),
                                 o.at("seed").get<std::uint64_t>()};
    const fs::path made = dir / "made" / world::office_key(spec);
    if (!fs::exists(made)) {
      ASSERT_EQ(officebot("office generate --rooms " + std::to_string(spec.rooms) + " --corridor " +
                          std::string(world::corridor_name(spec.corridor)) + " --seed " + std::to_string(spec.seed) +
                          " --out " + made.string())
                    .code,
                0);
    }
    const nlohmann::json path =
        nlohmann::json::parse(test::read_file(dir / "out/runs" / t.at("run").get<std::string>() / "path.json"));
    EXPECT_EQ(path.at("office").at("sha256"), lab::sha256_file(made / "office.yaml")) << t.at("run") << " " << key;
    EXPECT_EQ(path.at("office").at("name"), "generated office " + world::office_key(spec));
    EXPECT_EQ(t.at("metrics").at("steps"), 150);
  }
  // The report's trajectory figure was drawn over the generated office.
  EXPECT_TRUE(fs::is_regular_file(dir / "out/figures/generated-test-path.png"));
  // `officebot report` in another process makes the office again from the params.
  fs::remove(dir / "out/figures/generated-test-path.png");
  const Outcome rep = officebot("report " + (dir / "out").string());
  ASSERT_EQ(rep.code, 0) << rep.output;
  EXPECT_TRUE(fs::is_regular_file(dir / "out/figures/generated-test-path.png"));
}

TEST(OfficeCli, BadOfficeParamsAreRefusedAtTheirLine) {
  const fs::path dir = test::scratch("office_cli_lab_bad");
  const std::string base = test::read_file(test::source_dir() / "tests/data/lab/generated.yaml");
  struct Bad {
    std::string from, to, says;
    int line;  // the office map's line in params (13), in the variant (21), or the sweep's (23)
  };
  for (const Bad& b : {Bad{"{corridor: L, rooms: 5, seed: 3}", "{corridor: Y, rooms: 5, seed: 3}",
                           "office: corridor: expected straight, L, T or U, got 'Y'", 13},
                       Bad{"{corridor: L, rooms: 5, seed: 3}", "{corridor: U, rooms: 3, seed: 3}",
                           "office: rooms: a U corridor holds 4 to 8 rooms, not 3", 13},
                       Bad{"{corridor: L, rooms: 5, seed: 3}", "{corridor: L, rooms: 5, colour: red}",
                           "office: unknown key 'colour' (expected corridor, rooms, seed)", 13},
                       Bad{"office.seed: [3, 4]", "office.seed: [3, x]", "expected an integer for seed, got 'x'", 23},
                       Bad{"{corridor: T, rooms: 4}", "{corridor: T, rooms: 12}", "office: rooms: expected 3 to 8 rooms, got 12", 21}}) {
    std::string text = base;
    text.replace(text.find(b.from), b.from.size(), b.to);
    // The copy lives in the scratch folder: its asset paths point back into the repository.
    for (std::size_t at; (at = text.find("../../../assets/")) != std::string::npos;) {
      text.replace(at, 16, (test::source_dir() / "assets").string() + "/");
    }
    const fs::path file = test::write_file(dir / "bad.yaml", text);
    const Outcome r = officebot("validate " + file.string());
    EXPECT_EQ(r.code, 2) << b.to << ": " << r.output;
    // file:line:column at the bad value.
    EXPECT_NE(r.output.find("bad.yaml:" + std::to_string(b.line) + ":"), std::string::npos) << b.to << ": " << r.output;
    EXPECT_NE(r.output.find(b.says), std::string::npos) << b.to << ": " << r.output;
  }
}

}  // namespace
}  // namespace officebot::app
