// The EGL surfaceless backend (render/context.*, GlBackend::Egl): its context is the one OSMesa
// gives, the gl* functions (libOSMesa's) reach it, it takes turns with OSMesa contexts in one
// thread, and the golden scenes render through it to the same goldens (docs/rendering.md,
// "Two backends").
#include <gtest/gtest.h>

#include <dlfcn.h>

#include <cstdlib>
#include <string>
#include <thread>

#include "officebot/render/camera.hpp"
#include "officebot/render/context.hpp"
#include "officebot/render/gl_api.hpp"
#include "officebot/render/gl_objects.hpp"
#include "officebot/render/lighting.hpp"
#include "officebot/render/png.hpp"
#include "officebot/render/top_down.hpp"
#include "render/render_support.hpp"

namespace officebot::render {
namespace {

// Max per-pixel difference (largest channel, 0..255) and the number of pixels that differ at all.
struct PixelDifference {
  int max = 0;
  long differing = 0;
};

PixelDifference difference(const Image& a, const Image& b) {
  PixelDifference d;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const auto *p = a.at(x, y), *q = b.at(x, y);
      const int e = std::max({std::abs(p[0] - q[0]), std::abs(p[1] - q[1]), std::abs(p[2] - q[2])});
      d.max = std::max(d.max, e);
      d.differing += e > 0 ? 1 : 0;
    }
  return d;
}

Image golden(const std::string& name) { return read_png(std::filesystem::path(OFFICEBOT_GOLDEN_DIR) / (name + ".png")); }

// The golden frame's view: the corridor's west part looking east, 8 degrees left; door 4 closed.
Image corridor_frame(OsmesaCamera& camera) {
  world::SceneState scene = camera.renderer().start_state();
  for (std::size_t i = 0; i < test::builtin_office().doors.size(); ++i)
    if (test::builtin_office().doors[i].room == 4) scene.door_open[i] = false;
  const double heading = 8.0 * M_PI / 180.0;
  return camera.capture(scene, test::camera_pose({0.35, 0.58, 0.03}, {std::cos(heading), std::sin(heading)}), {});
}

// "osmesa" and "egl" name the backends; anything else is refused naming both; $OFFICEBOT_GL
// chooses the default (unset or empty: OSMesa).
TEST(GlBackend, NamesAndTheEnvironment) {
  EXPECT_EQ(parse_gl_backend("osmesa"), GlBackend::OSMesa);
  EXPECT_EQ(parse_gl_backend("egl"), GlBackend::Egl);
  EXPECT_STREQ(gl_backend_name(GlBackend::Egl), "egl");
  EXPECT_STREQ(gl_backend_name(GlBackend::OSMesa), "osmesa");
  try {
    (void)parse_gl_backend("EGL");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "'EGL' is not a GL backend: expected osmesa or egl");
  }
  const char* saved = std::getenv("OFFICEBOT_GL");
  const std::string before = saved ? saved : "";
  ::unsetenv("OFFICEBOT_GL");
  EXPECT_EQ(gl_backend_from_environment(), GlBackend::OSMesa);
  ::setenv("OFFICEBOT_GL", "egl", 1);
  EXPECT_EQ(gl_backend_from_environment(), GlBackend::Egl);
  {
    GlContext context;  // the environment's backend
    EXPECT_EQ(context.backend(), GlBackend::Egl);
  }
  ::setenv("OFFICEBOT_GL", "vulkan", 1);
  try {
    (void)gl_backend_from_environment();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "OFFICEBOT_GL: 'vulkan' is not a GL backend: expected osmesa or egl");
  }
  EXPECT_THROW(GlContext{}, GlError);
  if (saved) {
    ::setenv("OFFICEBOT_GL", before.c_str(), 1);
  } else {
    ::unsetenv("OFFICEBOT_GL");
  }
}

// EGL gives what OSMesa gives: a core context of the same version from llvmpipe.
TEST(EglContext, IsTheSameCoreContextAsOsmesa) {
  std::string osmesa_version, osmesa_renderer;
  {
    GlContext osmesa(GlBackend::OSMesa);
    osmesa_version = osmesa.version();
    osmesa_renderer = osmesa.renderer();
  }
  GlContext context(GlBackend::Egl);
  EXPECT_EQ(context.backend(), GlBackend::Egl);
  EXPECT_TRUE(context.is_current());
  EXPECT_TRUE(context.is_llvmpipe()) << context.renderer();
  EXPECT_EQ(context.version(), osmesa_version);
  EXPECT_EQ(context.renderer(), osmesa_renderer);
  GLint major = 0, minor = 0, profile = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_EQ(major * 10 + minor, 45);
  EXPECT_EQ(profile, GL_CONTEXT_CORE_PROFILE_BIT);
  ASSERT_NE(std::getenv("LP_NUM_THREADS"), nullptr);
}

// The symbol-dispatch fact the EGL backend rests on, and the link-order trap: the gl* functions
// this program calls are libOSMesa's (with libGL earlier on the link line they would be libGL's
// and do nothing), and through Mesa's shared dispatch (libglapi) they reach an EGL context: a
// clear to (0.2, 0.4, 0.6) reads back as exactly (51, 102, 153) on both backends.
TEST(EglContext, OsmesaGlFunctionsReachTheEglContext) {
  Dl_info info{};
  ASSERT_NE(::dladdr(reinterpret_cast<void*>(&glClear), &info), 0);
  ASSERT_NE(info.dli_fname, nullptr);
  EXPECT_NE(std::string(info.dli_fname).find("libOSMesa.so"), std::string::npos) << info.dli_fname;
  ASSERT_NE(::dladdr(reinterpret_cast<void*>(&glReadPixels), &info), 0);
  EXPECT_NE(std::string(info.dli_fname).find("libOSMesa.so"), std::string::npos) << info.dli_fname;
  for (const GlBackend backend : {GlBackend::Egl, GlBackend::OSMesa}) {
    GlContext context(backend);
    RenderTarget target(8, 6);
    target.bind();
    glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    Image image(8, 6);
    target.read_rgb(image.rgb.data());
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    for (int y : {0, 5})
      for (int x : {0, 7}) {
        EXPECT_EQ(image.at(x, y)[0], 51) << gl_backend_name(backend);
        EXPECT_EQ(image.at(x, y)[1], 102) << gl_backend_name(backend);
        EXPECT_EQ(image.at(x, y)[2], 153) << gl_backend_name(backend);
      }
  }
}

// Moves keep the EGL context; a moved-from one owns nothing.
TEST(EglContext, MovesKeepTheContext) {
  GlContext a(GlBackend::Egl);
  GlContext b(std::move(a));
  EXPECT_FALSE(a.is_current());  // NOLINT(bugprone-use-after-move): checking the moved-from state
  EXPECT_TRUE(b.is_current());
  EXPECT_THROW(a.make_current(), GlError);
  GlContext c(GlBackend::Egl);
  EXPECT_TRUE(c.is_current());
  EXPECT_FALSE(b.is_current());
  b.make_current();
  EXPECT_TRUE(b.is_current());
  EXPECT_FALSE(c.is_current());
  b.release();
  EXPECT_FALSE(b.is_current());
}

// An EGL camera, an OSMesa camera and an EGL figure take turns in one thread: each capture
// reaches its own context (only it is current afterwards), and the two cameras' frames are the
// same bytes before and after the turns.
TEST(EglContext, TakesTurnsWithOsmesaInOneThread) {
  const auto& office = test::builtin_office();
  const Eigen::Isometry3d pose = test::camera_pose({0.30, 0.62, 0.03}, {1.0, 0.15});
  OsmesaCamera egl(office, Lighting{}, GlBackend::Egl);
  OsmesaCamera osmesa(office, Lighting{}, GlBackend::OSMesa);
  const Image first = egl.capture(egl.renderer().start_state(), pose, {});
  EXPECT_TRUE(egl.context().is_current());
  const Image second = osmesa.capture(osmesa.renderer().start_state(), pose, {});
  EXPECT_TRUE(osmesa.context().is_current());
  EXPECT_FALSE(egl.context().is_current());
  TopDownFigure figure(office, {}, GlBackend::Egl);
  const Image map = figure.render({});
  EXPECT_TRUE(figure.context().is_current());
  EXPECT_FALSE(osmesa.context().is_current());
  const Image third = egl.capture(egl.renderer().start_state(), pose, {});
  EXPECT_TRUE(egl.context().is_current());
  EXPECT_FALSE(figure.context().is_current());
  const Image fourth = osmesa.capture(osmesa.renderer().start_state(), pose, {});
  EXPECT_EQ(first.rgb, second.rgb);
  EXPECT_EQ(first.rgb, third.rgb);
  EXPECT_EQ(first.rgb, fourth.rgb);
  EXPECT_EQ(map.width, figure.view().width());
  EXPECT_GT(test::dominant_saturated_hue(first).saturated_fraction, 0.01);  // not a blank frame
}

// One EGL context per thread, as the runner's workers have: two threads render the frame byte
// for byte as this thread does on OSMesa.
TEST(EglContext, OneContextPerThreadRendersAsOsmesa) {
  const auto& office = test::builtin_office();
  const Eigen::Isometry3d pose = test::camera_pose({0.30, 0.62, 0.03}, {1.0, 0.15});
  auto render = [&](GlBackend backend) {
    OsmesaCamera camera(office, Lighting{}, backend);
    Image last;
    for (int i = 0; i < 20; ++i) last = camera.capture(camera.renderer().start_state(), pose, {});
    return last;
  };
  Image a, b;
  std::thread ta([&] { a = render(GlBackend::Egl); });
  std::thread tb([&] { b = render(GlBackend::Egl); });
  ta.join();
  tb.join();
  const Image here = render(GlBackend::OSMesa);
  ASSERT_EQ(a.rgb.size(), 160u * 120u * 3u);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.rgb, here.rgb);
}

// The golden camera frame (default lighting) and every preset's, the GLSL 4.00 per-pixel ones
// (shadows: a cube-map array of shadow maps) included, rendered through EGL: measured identical
// to the goldens made on OSMesa, byte for byte (max difference 0, no pixel differs).
TEST(GoldenEgl, CameraFramesEqualTheGoldens) {
  for (const std::string& name : lighting_preset_names()) {
    OsmesaCamera camera(test::builtin_office(), lighting_preset(name), GlBackend::Egl);
    const Image frame = corridor_frame(camera);
    const Image expected = golden(name == "default" ? "camera-corridor" : "camera-corridor-" + name);
    ASSERT_EQ(frame.width, expected.width);
    ASSERT_EQ(frame.height, expected.height);
    const PixelDifference d = difference(frame, expected);
    EXPECT_EQ(d.max, 0) << name;
    EXPECT_EQ(d.differing, 0) << name;
    ::testing::Test::RecordProperty("egl_" + name + "_max", d.max);
    ::testing::Test::RecordProperty("egl_" + name + "_differing", static_cast<int>(d.differing));
  }
}

// The golden top-down figure (4x multisampled, text from the glyph atlas) through EGL: the same.
TEST(GoldenEgl, TopDownFigureEqualsTheGolden) {
  TopDownFigure figure(test::builtin_office(), {}, GlBackend::Egl);
  Trajectory t;
  t.label = "room 2 -> room 1";
  t.colour = {0.80f, 0.10f, 0.45f};
  t.points = {{1.20, 0.98}, {1.05, 0.85}, {1.05, 0.62}, {0.80, 0.58}, {0.55, 0.62}, {0.55, 0.85}, {0.40, 0.98}};
  const Image image = figure.render({t}, "golden figure");
  const Image expected = golden("top-down");
  ASSERT_EQ(image.width, expected.width);
  ASSERT_EQ(image.height, expected.height);
  const PixelDifference d = difference(image, expected);
  EXPECT_EQ(d.max, 0);
  EXPECT_EQ(d.differing, 0);
}

}  // namespace
}  // namespace officebot::render
