// The OSMesa context (render/context.*) and render targets (render/gl_objects.*): what we asked
// for is what we got, several framebuffer sizes in one context, and one context per thread.
#include <gtest/gtest.h>

#include <cstdlib>
#include <thread>

#include "officebot/render/camera.hpp"
#include "officebot/render/context.hpp"
#include "officebot/render/gl_objects.hpp"
#include "officebot/render/top_down.hpp"
#include "render/render_support.hpp"

namespace officebot::render {
namespace {

// A 4.5 core context from llvmpipe, with LP_NUM_THREADS set (to 0 unless the user chose).
TEST(GlContext, IsCoreProfileOnLlvmpipe) {
  GlContext context;
  EXPECT_TRUE(context.is_current());
  EXPECT_TRUE(context.is_llvmpipe()) << context.renderer();
  EXPECT_NE(context.version().find("Core Profile"), std::string::npos) << context.version();
  GLint major = 0, minor = 0;
  gl->GetIntegerv(GL_MAJOR_VERSION, &major);
  gl->GetIntegerv(GL_MINOR_VERSION, &minor);
  EXPECT_GE(major * 10 + minor, 33);
  ASSERT_NE(std::getenv("LP_NUM_THREADS"), nullptr);
  EXPECT_STREQ(std::getenv("LP_NUM_THREADS"), "0");
}

// Moving a context moves the GL state with it; the moved-from one owns nothing.
TEST(GlContext, MovesKeepTheContext) {
  GlContext a;
  GlContext b(std::move(a));
  EXPECT_FALSE(a.is_current());  // NOLINT(bugprone-use-after-move): checking the moved-from state
  EXPECT_TRUE(b.is_current());
  EXPECT_THROW(a.make_current(), GlError);
  GlContext c;
  EXPECT_TRUE(c.is_current());
  b.make_current();
  EXPECT_TRUE(b.is_current());
  EXPECT_FALSE(c.is_current());
}

// Render targets of three sizes in one context: each clears to the exact colour, at its size.
TEST(RenderTarget, SeveralSizesInOneContext) {
  GlContext context;
  for (const auto& [w, h] : {std::pair{80, 60}, std::pair{640, 480}, std::pair{33, 17}}) {
    RenderTarget target(w, h);
    target.bind();
    gl->ClearColor(0.2f, 0.4f, 0.6f, 1.0f);
    gl->Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    Image image(w, h);
    target.read_rgb(image.rgb.data());
    for (int y : {0, h - 1})
      for (int x : {0, w - 1}) {
        EXPECT_EQ(image.at(x, y)[0], 51);
        EXPECT_EQ(image.at(x, y)[1], 102);
        EXPECT_EQ(image.at(x, y)[2], 153);
      }
  }
  EXPECT_THROW(RenderTarget(0, 10), GlError);
}

// A shader that does not compile says which program and why.
TEST(GlObjects, ShaderErrorsNameTheProgram) {
  GlContext context;
  try {
    (void)build_program("broken", "#version 330 core\nvoid main() { gl_Position = nope; }\n",
                        "#version 330 core\nout vec4 c; void main() { c = vec4(1); }\n");
    FAIL() << "expected GlError";
  } catch (const GlError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("broken: vertex shader does not compile", 0), 0u) << e.what();
  }
}

// One context per thread: two threads, each with its own camera, render the same frame
// byte for byte, and the same as this thread does.
TEST(GlContext, OneContextPerThreadRendersIdentically) {
  const auto& office = test::builtin_office();
  const Eigen::Isometry3d pose = test::camera_pose({0.30, 0.62, 0.03}, {1.0, 0.15});
  auto render = [&] {
    OsmesaCamera camera(office);
    Image last;
    for (int i = 0; i < 20; ++i) last = camera.capture(camera.renderer().start_state(), pose, {});
    return last;
  };
  Image a, b;
  std::thread ta([&] { a = render(); });
  std::thread tb([&] { b = render(); });
  ta.join();
  tb.join();
  const Image here = render();
  ASSERT_EQ(a.rgb.size(), 160u * 120u * 3u);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.rgb, here.rgb);
  // Not trivially equal: the frame has content (door 1's red among the greys).
  EXPECT_GT(test::dominant_saturated_hue(a).saturated_fraction, 0.01);
}

// Several contexts take turns in one thread: a camera, a figure, the camera again.
TEST(GlContext, ContextsTakeTurnsInOneThread) {
  const auto& office = test::builtin_office();
  const Eigen::Isometry3d pose = test::camera_pose({0.30, 0.62, 0.03}, {1.0, 0.15});
  OsmesaCamera camera(office);
  const Image before = camera.capture(camera.renderer().start_state(), pose, {});
  TopDownFigure figure(office);
  EXPECT_TRUE(figure.context().is_current());
  const Image map = figure.render({});
  EXPECT_FALSE(camera.context().is_current());
  const Image after = camera.capture(camera.renderer().start_state(), pose, {});
  EXPECT_TRUE(camera.context().is_current());
  EXPECT_EQ(before.rgb, after.rgb);
  EXPECT_EQ(map.width, figure.view().width());
}

}  // namespace
}  // namespace officebot::render
