// The EGL surfaceless backend (render/context.*, GlBackend::Egl): its context is the one OSMesa
// gives, GL calls reach it through its own table (eglGetProcAddress; render/gl_api.hpp), it takes
// turns with OSMesa contexts in one thread, and the golden scenes render through it to the same
// goldens (docs/rendering.md, "Two backends"). Built and run without OSMesa too (the sub-build of
// tests/render/no_osmesa_build_test.cmake): the tests that need an OSMesa context skip there.
#include <gtest/gtest.h>

#include <dlfcn.h>

#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "officebot/render/bare_frame.hpp"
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
  if (!gl_backend_built(GlBackend::OSMesa)) GTEST_SKIP() << "this build has no OSMesa backend";
  EXPECT_TRUE(gl_backend_built(GlBackend::OSMesa));
  EXPECT_EQ(default_gl_backend(), GlBackend::OSMesa);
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

// A build without OSMesa (OFFICEBOT_WITH_OSMESA=OFF): EGL is the default, and OSMesa, asked by
// name, in $OFFICEBOT_GL or in code, is refused saying that this build has none.
TEST(GlBackend, WithoutOsmesaEglIsTheDefaultAndOsmesaIsRefused) {
  if (gl_backend_built(GlBackend::OSMesa)) GTEST_SKIP() << "this build has OSMesa (NamesAndTheEnvironment covers it)";
  const std::string no_osmesa =
      "this build of officebot has no OSMesa backend (configured with OFFICEBOT_WITH_OSMESA=OFF): choose --gl egl";
  EXPECT_EQ(default_gl_backend(), GlBackend::Egl);
  EXPECT_TRUE(gl_backend_built(GlBackend::Egl));
  EXPECT_EQ(parse_gl_backend("egl"), GlBackend::Egl);
  try {
    (void)parse_gl_backend("osmesa");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "'osmesa': " + no_osmesa);
  }
  try {
    (void)parse_gl_backend("vulkan");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "'vulkan' is not a GL backend: expected egl (this build has no OSMesa)");
  }
  const char* saved = std::getenv("OFFICEBOT_GL");
  const std::string before = saved ? saved : "";
  ::unsetenv("OFFICEBOT_GL");
  EXPECT_EQ(gl_backend_from_environment(), GlBackend::Egl);
  {
    GlContext context;  // the default: EGL
    EXPECT_EQ(context.backend(), GlBackend::Egl);
    EXPECT_TRUE(context.is_current());
  }
  ::setenv("OFFICEBOT_GL", "osmesa", 1);
  try {
    (void)gl_backend_from_environment();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "OFFICEBOT_GL: 'osmesa': " + no_osmesa);
  }
  if (saved) {
    ::setenv("OFFICEBOT_GL", before.c_str(), 1);
  } else {
    ::unsetenv("OFFICEBOT_GL");
  }
  try {
    GlContext osmesa(GlBackend::OSMesa);
    FAIL() << "expected GlError";
  } catch (const GlError& e) {
    EXPECT_EQ(std::string(e.what()), no_osmesa);
  }
  try {
    BareFrame bare(test::builtin_office(), robot::CameraIntrinsics{}, benchmark_view(), GlBackend::OSMesa);
    FAIL() << "expected GlError";
  } catch (const GlError& e) {
    EXPECT_EQ(std::string(e.what()), no_osmesa);
  }
}

// EGL gives what OSMesa gives: a core context of the same version from llvmpipe.
TEST(EglContext, IsTheSameCoreContextAsOsmesa) {
  if (!gl_backend_built(GlBackend::OSMesa)) GTEST_SKIP() << "this build has no OSMesa backend";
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
  gl->GetIntegerv(GL_MAJOR_VERSION, &major);
  gl->GetIntegerv(GL_MINOR_VERSION, &minor);
  gl->GetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_EQ(major * 10 + minor, 45);
  EXPECT_EQ(profile, GL_CONTEXT_CORE_PROFILE_BIT);
  ASSERT_NE(std::getenv("LP_NUM_THREADS"), nullptr);
}

// The library a function pointer lies in ("" if dladdr cannot tell).
std::string library_of(GlProc f) {
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(f), &info) == 0 || info.dli_fname == nullptr) return "";
  return info.dli_fname;
}

// Each backend's GL calls go through its own table: EGL's from eglGetProcAddress (glvnd's
// dispatch, not libOSMesa: a build without OSMesa works the same way), OSMesa's from
// OSMesaGetProcAddress (Mesa's libglapi). A clear to (0.2, 0.4, 0.6) reads back as exactly
// (51, 102, 153) on both, through the thread's table `gl`, with no GL error.
TEST(EglContext, EachBackendCallsGlThroughItsOwnTable) {
  std::vector<GlBackend> backends{GlBackend::Egl};
  if (gl_backend_built(GlBackend::OSMesa)) backends.push_back(GlBackend::OSMesa);
  for (const GlBackend backend : backends) {
    GlContext context(backend);
    const GlApi& table = context.gl_api();
    EXPECT_EQ(gl.operator->(), &table) << gl_backend_name(backend);  // the thread's table is the context's
    const std::string library = library_of(reinterpret_cast<GlProc>(table.Clear));
    if (backend == GlBackend::Egl) {
      EXPECT_STREQ(table.source(), "eglGetProcAddress");
      EXPECT_EQ(library.find("libOSMesa"), std::string::npos) << library;
    } else {
      EXPECT_STREQ(table.source(), "OSMesaGetProcAddress");
    }
    EXPECT_EQ(library.find("libGL.so"), std::string::npos) << library;  // the platform note's trap
    ::testing::Test::RecordProperty(std::string(gl_backend_name(backend)) + "_glClear_library", library);
    RenderTarget target(8, 6);
    target.bind();
    gl->ClearColor(0.2f, 0.4f, 0.6f, 1.0f);
    gl->Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    Image image(8, 6);
    target.read_rgb(image.rgb.data());
    EXPECT_EQ(gl->GetError(), static_cast<GLenum>(GL_NO_ERROR));
    for (int y : {0, 5})
      for (int x : {0, 7}) {
        EXPECT_EQ(image.at(x, y)[0], 51) << gl_backend_name(backend);
        EXPECT_EQ(image.at(x, y)[1], 102) << gl_backend_name(backend);
        EXPECT_EQ(image.at(x, y)[2], 153) << gl_backend_name(backend);
      }
  }
}

// Why a table per backend: EGL's functions (glvnd's stubs) reach only a context glvnd made
// current, so with an OSMesa context current its clear does nothing, while OSMesa's table (the
// thread's `gl`) clears.
TEST(EglContext, TheEglTableDoesNotReachAnOsmesaContext) {
  if (!gl_backend_built(GlBackend::OSMesa)) GTEST_SKIP() << "this build has no OSMesa backend";
  GlContext egl(GlBackend::Egl);
  const GlApi& egl_table = egl.gl_api();
  GlContext osmesa(GlBackend::OSMesa);
  ASSERT_TRUE(osmesa.is_current());
  ASSERT_NE(gl.operator->(), &egl_table);
  RenderTarget target(4, 4);
  target.bind();
  gl->ClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  gl->Clear(GL_COLOR_BUFFER_BIT);
  egl_table.ClearColor(0.2f, 0.4f, 0.6f, 1.0f);
  egl_table.Clear(GL_COLOR_BUFFER_BIT);
  Image image(4, 4);
  target.read_rgb(image.rgb.data());
  EXPECT_EQ(image.at(2, 2)[0], 0);
  EXPECT_EQ(image.at(2, 2)[2], 0);
  gl->ClearColor(0.2f, 0.4f, 0.6f, 1.0f);
  gl->Clear(GL_COLOR_BUFFER_BIT);
  target.read_rgb(image.rgb.data());
  EXPECT_EQ(image.at(2, 2)[0], 51);
  EXPECT_EQ(image.at(2, 2)[2], 153);
}

// A lookup that lacks a function is an error naming it and where it was looked up; so is a GL
// call in a thread that never had a context.
TEST(GlApi, MissingFunctionsAndNoContextAreClearErrors) {
  static const auto lookup = [](const char* name) -> GlProc {
    return std::string(name) == "glBlitFramebuffer" ? nullptr : reinterpret_cast<GlProc>(&library_of);
  };
  try {
    GlApi table("testGetProcAddress", lookup);
    FAIL() << "expected GlError";
  } catch (const GlError& e) {
    EXPECT_STREQ(e.what(), "testGetProcAddress gives no glBlitFramebuffer (an OpenGL 3.3 core function)");
  }
  std::string error;
  std::thread([&] {
    try {
      (void)gl->GetError();
    } catch (const GlError& e) {
      error = e.what();
    }
  }).join();
  EXPECT_EQ(error, "a GL call in a thread where no GlContext was made current (make a GlContext, or call make_current, first)");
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
  if (!gl_backend_built(GlBackend::OSMesa)) GTEST_SKIP() << "this build has no OSMesa backend";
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
  if (!gl_backend_built(GlBackend::OSMesa)) GTEST_SKIP() << "this build has no OSMesa backend";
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
