// Tests --gl osmesa|egl and $OFFICEBOT_GL (app/cli_common.cpp's gl_option) on the officebot
// command line, run as a user would: the choice, its errors, and the same bytes on both backends
// whatever llvmpipe's thread count (docs/rendering.md, "Two backends").
#include <gtest/gtest.h>

#include <string>

#include "officebot/render/png.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace officebot::app {
namespace {

using officebot::test::officebot;
using officebot::test::Outcome;

// `officebot ARGS` with environment assignments in front ("A=1 B=2").
Outcome officebot_with(const std::string& environment, const std::string& args) {
  return test::shell(environment + " " + std::string(OFFICEBOT_BIN) + " " + args);
}

// An unknown backend, in the option or in the variable, is refused with exit 2 naming the
// allowed values, before anything is written; the option overrides the variable.
TEST(GlCli, UnknownBackendIsRefusedNamingTheAllowedOnes) {
  const auto dir = test::scratch("gl_cli_unknown");
  const Outcome option = officebot("render --gl vulkan --out " + (dir / "a.png").string());
  EXPECT_EQ(option.code, 2);
  EXPECT_NE(option.output.find("--gl: 'vulkan' is not a GL backend: expected osmesa or egl"), std::string::npos)
      << option.output;
  const Outcome variable = officebot_with("OFFICEBOT_GL=vulkan", "render --out " + (dir / "b.png").string());
  EXPECT_EQ(variable.code, 2);
  EXPECT_NE(variable.output.find("OFFICEBOT_GL: 'vulkan' is not a GL backend: expected osmesa or egl"),
            std::string::npos)
      << variable.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "a.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "b.png"));
  const Outcome overridden = officebot_with("OFFICEBOT_GL=vulkan", "render --gl osmesa --out " + (dir / "c.png").string());
  EXPECT_EQ(overridden.code, 0) << overridden.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "c.png"));
}

// EGL not available at run time (here: glvnd given no vendor library, as on a machine without
// libegl-mesa0) is one clear error with exit 1, not a crash and not a silent OSMesa frame.
TEST(GlCli, EglMissingIsAClearError) {
  const auto dir = test::scratch("gl_cli_missing");
  const std::string no_vendor = "__EGL_VENDOR_LIBRARY_FILENAMES=" + (dir / "no-such-vendor.json").string();
  for (const std::string& how : {std::string("--gl egl"), std::string()}) {
    const std::string environment = no_vendor + (how.empty() ? " OFFICEBOT_GL=egl" : "");
    const Outcome r = officebot_with(environment, "render " + how + " --out " + (dir / "a.png").string());
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_NE(r.output.find("officebot: error: EGL backend: libEGL.so.1 offers no EGL_MESA_platform_surfaceless"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "a.png"));
  }
}

// Every command that renders takes --gl.
TEST(GlCli, EveryRenderingCommandTakesTheOption) {
  for (const char* command : {"render", "frames", "episode", "drive", "run", "merge", "report", "bench"}) {
    const Outcome r = officebot(std::string(command) + " --help");
    EXPECT_EQ(r.code, 0) << command;
    EXPECT_NE(r.output.find("--gl TEXT"), std::string::npos) << command << "\n" << r.output;
  }
}

// The same camera frame (default lighting, and shadows: the GLSL 4.00 path) and the same
// top-down figure, byte for byte, from --gl osmesa and --gl egl (or OFFICEBOT_GL=egl), with
// llvmpipe rasterising in the calling thread (LP_NUM_THREADS=0) or in 2 threads.
TEST(GlCli, BothBackendsGiveTheSameBytesWhateverTheThreadCount) {
  const auto dir = test::scratch("gl_cli_same");
  int n = 0;
  const auto render = [&](const std::string& environment, const std::string& args) {
    const auto file = dir / ("f" + std::to_string(n++) + ".png");
    const Outcome r = officebot_with(environment, "render " + args + " --out " + file.string());
    EXPECT_EQ(r.code, 0) << environment << " " << args << "\n" << r.output;
    return render::read_png(file);
  };
  for (const std::string view : {"--pose 0.35,0.58,8 --closed 4 --width 320 --height 240",
                                 "--pose 0.35,0.58,8 --closed 4 --lighting shadows", "--top-down --closed 2"}) {
    const Image reference = render("LP_NUM_THREADS=0", "--gl osmesa " + view);
    ASSERT_GT(reference.width, 0) << view;
    EXPECT_EQ(render("LP_NUM_THREADS=2", "--gl osmesa " + view).rgb, reference.rgb) << view;
    EXPECT_EQ(render("LP_NUM_THREADS=0", "--gl egl " + view).rgb, reference.rgb) << view;
    EXPECT_EQ(render("LP_NUM_THREADS=2", "--gl egl " + view).rgb, reference.rgb) << view;
    EXPECT_EQ(render("LP_NUM_THREADS=0 OFFICEBOT_GL=egl", view).rgb, reference.rgb) << view;
  }
}

// A real episode (camera every step, perception on its frames) gives the same trace on both
// backends, step for step.
TEST(GlCli, EpisodeTraceIsTheSameOnBothBackends) {
  const auto dir = test::scratch("gl_cli_episode");
  const auto run = [&](const std::string& backend) {
    const Outcome r = officebot("episode --from 2 --to 1 --max-steps 300 --quiet --gl " + backend + " --out " +
                                (dir / backend).string());
    EXPECT_EQ(r.code, 0) << r.output;
    return test::read_file(dir / backend / "trace.csv");
  };
  const std::string osmesa = run("osmesa"), egl = run("egl");
  EXPECT_EQ(std::count(osmesa.begin(), osmesa.end(), '\n'), 301);
  EXPECT_EQ(egl, osmesa);
}

}  // namespace
}  // namespace officebot::app
