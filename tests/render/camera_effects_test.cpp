// Camera effects (render/camera_effects.*): each effect's measured size against its parameter,
// neutral parameters leave a frame byte-identical, noise depends only on seed and frame index.
#include <gtest/gtest.h>

#include <cmath>

#include "officebot/render/camera.hpp"
#include "officebot/render/camera_effects.hpp"
#include "render/render_support.hpp"

namespace officebot::render {
namespace {

Image uniform(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  Image im(w, h);
  for (std::size_t i = 0; i < im.rgb.size(); i += 3) {
    im.rgb[i] = r;
    im.rgb[i + 1] = g;
    im.rgb[i + 2] = b;
  }
  return im;
}

struct Moments {
  double mean = 0, sd = 0;
};

// Mean and standard deviation of (after - before) over every channel value.
Moments difference(const Image& before, const Image& after) {
  double s = 0, s2 = 0;
  const auto n = static_cast<double>(before.rgb.size());
  for (std::size_t i = 0; i < before.rgb.size(); ++i) {
    const double d = static_cast<double>(after.rgb[i]) - before.rgb[i];
    s += d;
    s2 += d * d;
  }
  const double mean = s / n;
  return {mean, std::sqrt(s2 / n - mean * mean)};
}

Image rendered_frame() {
  static const Image frame = [] {
    OsmesaCamera camera(test::builtin_office());
    return camera.capture(camera.renderer().start_state(),
                          test::camera_pose({0.35, 0.58, 0.045}, {std::cos(0.14), std::sin(0.14)}), {});
  }();
  return frame;
}

TEST(CameraEffects, NeutralParametersLeaveTheFrameByteIdentical) {
  const Image frame = rendered_frame();
  Image copy = frame;
  Rng rng = effects_stream(1, 0);
  apply_effects(CameraEffects{}, copy, rng);
  EXPECT_EQ(copy.rgb, frame.rgb);
  // Zero noise with explicit zeros, unit gains: still identical.
  CameraEffects e;
  e.gaussian_sigma = 0;
  e.shot_gain = 0;
  e.exposure = 1;
  e.colour_cast = {1, 1, 1};
  EXPECT_TRUE(e.is_identity());
  apply_effects(e, copy, rng);
  EXPECT_EQ(copy.rgb, frame.rgb);
}

// Additive read noise: the measured standard deviation of the added noise is the parameter
// (with the quantisation's 1/12 level^2 on top) and its mean is zero.
TEST(CameraEffects, GaussianNoiseHasTheGivenStandardDeviation) {
  for (double sigma : {1.0, 3.0, 8.0}) {
    const Image clean = uniform(320, 240, 128, 128, 128);
    Image noisy = clean;
    CameraEffects e;
    e.gaussian_sigma = sigma;
    Rng rng = effects_stream(7, 3);
    apply_effects(e, noisy, rng);
    const Moments m = difference(clean, noisy);
    EXPECT_NEAR(m.sd, std::sqrt(sigma * sigma + 1.0 / 12.0), 0.015 * sigma) << "sigma " << sigma;
    EXPECT_NEAR(m.mean, 0.0, 0.03) << "sigma " << sigma;
  }
}

// Shot noise: variance = shot_gain x level, measured at two levels.
TEST(CameraEffects, ShotNoiseVarianceGrowsWithTheSignal) {
  for (int level : {25, 100}) {
    const auto v = static_cast<std::uint8_t>(level);
    const Image clean = uniform(320, 240, v, v, v);
    Image noisy = clean;
    CameraEffects e;
    e.shot_gain = 2.0;
    Rng rng = effects_stream(7, 4);
    apply_effects(e, noisy, rng);
    const double expected = std::sqrt(2.0 * level + 1.0 / 12.0);
    EXPECT_NEAR(difference(clean, noisy).sd, expected, 0.02 * expected) << "level " << level;
  }
}

TEST(CameraEffects, ExposureAndColourCastScaleChannels) {
  Image im = uniform(16, 12, 200, 100, 50);
  CameraEffects e;
  e.exposure = 0.5;
  Rng rng(1);
  apply_effects(e, im, rng);
  EXPECT_EQ(im.at(3, 3)[0], 100);
  EXPECT_EQ(im.at(3, 3)[1], 50);
  EXPECT_EQ(im.at(3, 3)[2], 25);
  Image cast = uniform(16, 12, 100, 100, 100);
  CameraEffects c;
  c.colour_cast = {1.1, 1.0, 0.9};
  apply_effects(c, cast, rng);
  EXPECT_EQ(cast.at(5, 5)[0], 110);
  EXPECT_EQ(cast.at(5, 5)[1], 100);
  EXPECT_EQ(cast.at(5, 5)[2], 90);
  // Over-exposure clips at 255.
  Image bright = uniform(4, 4, 200, 200, 200);
  CameraEffects over;
  over.exposure = 2;
  apply_effects(over, bright, rng);
  EXPECT_EQ(bright.at(0, 0)[0], 255);
}

// Vignetting: the centre keeps its value, a corner pixel loses `vignetting` times its squared
// distance from the centre over the half-diagonal's.
TEST(CameraEffects, VignettingDarkensTheCornersByTheParameter) {
  Image im = uniform(160, 120, 200, 200, 200);
  CameraEffects e;
  e.vignetting = 0.4;
  Rng rng(1);
  apply_effects(e, im, rng);
  const double r2 = (79.5 * 79.5 + 59.5 * 59.5) / (80.0 * 80.0 + 60.0 * 60.0);
  EXPECT_NEAR(im.at(0, 0)[0], 200 * (1 - 0.4 * r2), 0.51);
  EXPECT_NEAR(im.at(159, 119)[1], 200 * (1 - 0.4 * r2), 0.51);
  EXPECT_NEAR(im.at(80, 60)[2], 200, 0.51);
}

// Blur: a uniform image is unchanged, a step edge is halfway at the edge and spreads over
// about the given standard deviation (the Gaussian's CDF at one sigma is 84%).
TEST(CameraEffects, BlurSpreadsAStepByItsSigma) {
  Image im(64, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 32; x < 64; ++x) im.at(x, y)[0] = im.at(x, y)[1] = im.at(x, y)[2] = 200;
  CameraEffects e;
  e.blur_sigma = 2.0;
  Rng rng(1);
  apply_effects(e, im, rng);
  // The edge lies between columns 31 and 32: columns 31.5 +- 2 px are at 16% and 84%.
  const double at = 0.5 * (im.at(31, 4)[0] + im.at(32, 4)[0]);
  EXPECT_NEAR(at, 100, 1.0);
  EXPECT_NEAR(0.5 * (im.at(33, 4)[0] + im.at(34, 4)[0]), 200 * 0.8413, 4.0);
  EXPECT_NEAR(0.5 * (im.at(29, 4)[0] + im.at(30, 4)[0]), 200 * 0.1587, 4.0);
  Image flat = uniform(32, 32, 77, 77, 77);
  const Image before = flat;
  apply_effects(e, flat, rng);
  EXPECT_EQ(flat.rgb, before.rgb);
}

// The stream of a frame depends on the seed, the frame index and the level only.
TEST(CameraEffects, NoiseDependsOnSeedAndFrameOnly) {
  const Image frame = rendered_frame();
  CameraEffects e;
  e.gaussian_sigma = 4;
  e.shot_gain = 1;
  auto noisy = [&](std::uint64_t seed, std::uint64_t index, const std::string& level) {
    Image im = frame;
    Rng rng = effects_stream(seed, index, level);
    apply_effects(e, im, rng);
    return im.rgb;
  };
  const auto a = noisy(5, 9, "low");
  (void)noisy(5, 8, "low");  // another frame in between changes nothing
  EXPECT_EQ(noisy(5, 9, "low"), a);
  EXPECT_NE(noisy(5, 10, "low"), a);
  EXPECT_NE(noisy(6, 9, "low"), a);
  EXPECT_NE(noisy(5, 9, "high"), a);
}

TEST(CameraEffects, SpecsParseAndPrintBack) {
  const CameraEffects e = parse_effects("gaussian_sigma=4,shot_gain=0.5,blur_sigma=0.8,exposure=1.2,vignetting=0.3,colour_cast=1.1/1/0.9");
  EXPECT_DOUBLE_EQ(e.gaussian_sigma, 4);
  EXPECT_DOUBLE_EQ(e.shot_gain, 0.5);
  EXPECT_DOUBLE_EQ(e.blur_sigma, 0.8);
  EXPECT_DOUBLE_EQ(e.exposure, 1.2);
  EXPECT_DOUBLE_EQ(e.vignetting, 0.3);
  EXPECT_DOUBLE_EQ(e.colour_cast[0], 1.1);
  EXPECT_DOUBLE_EQ(e.colour_cast[2], 0.9);
  EXPECT_EQ(parse_effects(to_string(e)), e);
  EXPECT_EQ(to_string(CameraEffects{}), "none");
  EXPECT_TRUE(parse_effects("none").is_identity());
  try {
    (void)parse_effects("gausian_sigma=3");
    FAIL() << "no error for a misspelt key";
  } catch (const std::invalid_argument& err) {
    EXPECT_NE(std::string(err.what()).find("unknown key 'gausian_sigma'"), std::string::npos) << err.what();
  }
  EXPECT_THROW((void)parse_effects("gaussian_sigma=-1"), std::invalid_argument);
  EXPECT_THROW((void)parse_effects("colour_cast=1/1"), std::invalid_argument);
  EXPECT_THROW((void)parse_effects("vignetting=1.5"), std::invalid_argument);
}

}  // namespace
}  // namespace officebot::render
