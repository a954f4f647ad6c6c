#include "officebot/render/camera_effects.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace officebot::render {
namespace {

void check(double v, const char* name, bool positive = false) {
  if (!std::isfinite(v) || v < 0 || (positive && v == 0))
    throw std::invalid_argument(std::string("camera effects: ") + name + " must be " +
                                (positive ? "positive" : "non-negative") + " and finite");
}

// Standard normal deviates for image noise: Box-Muller in single precision on two 24-bit
// uniforms from one 64-bit draw, both outputs used (about 3x faster than Rng::normal; the tails
// end at 5.8 sigma, far beyond what 8-bit levels resolve).
class ImageNoise {
 public:
  explicit ImageNoise(Rng& rng) : rng_(rng) {}
  float operator()() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const std::uint64_t x = rng_.next();
    const float u1 = static_cast<float>((x >> 40) + 1) * 0x1p-24f;          // (0, 1]
    const float u2 = static_cast<float>((x >> 16) & 0xffffffu) * 0x1p-24f;  // [0, 1)
    const float r = std::sqrt(-2.0f * std::log(u1));
    const float a = 6.28318530717958647692f * u2;
    spare_ = r * std::sin(a);
    has_spare_ = true;
    return r * std::cos(a);
  }

 private:
  Rng& rng_;
  float spare_ = 0;
  bool has_spare_ = false;
};

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

bool CameraEffects::is_identity() const {
  return gaussian_sigma == 0 && shot_gain == 0 && blur_sigma == 0 && exposure == 1 && vignetting == 0 &&
         colour_cast[0] == 1 && colour_cast[1] == 1 && colour_cast[2] == 1;
}

Rng effects_stream(std::uint64_t seed, std::uint64_t frame_index, const std::string& level) {
  return Rng(seed).derive("camera-effects").derive(level).derive(frame_index);
}

void apply_effects(const CameraEffects& e, Image& image, Rng& noise) {
  check(e.gaussian_sigma, "gaussian_sigma");
  check(e.shot_gain, "shot_gain");
  check(e.blur_sigma, "blur_sigma");
  check(e.exposure, "exposure");
  check(e.vignetting, "vignetting");
  for (double c : e.colour_cast) check(c, "colour_cast");
  if (e.vignetting > 1) throw std::invalid_argument("camera effects: vignetting must be at most 1");
  if (e.is_identity() || image.empty()) return;

  const int w = image.width, h = image.height;
  const std::size_t n = static_cast<std::size_t>(w) * h * 3;
  std::vector<float> v(image.rgb.begin(), image.rgb.end());
  // 1. Blur (float, so that later stages see unrounded values).
  if (e.blur_sigma > 0) {
    cv::Mat m(h, w, CV_32FC3, v.data());
    cv::GaussianBlur(m, m, cv::Size(0, 0), e.blur_sigma, e.blur_sigma, cv::BORDER_REFLECT);
  }
  // 2-4. Vignetting, exposure and colour cast: one gain per pixel and channel.
  const bool vignette = e.vignetting > 0;
  const bool gains = e.exposure != 1 || e.colour_cast[0] != 1 || e.colour_cast[1] != 1 || e.colour_cast[2] != 1;
  if (vignette || gains) {
    const double cx = 0.5 * w, cy = 0.5 * h, r2_max = cx * cx + cy * cy;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        double g = e.exposure;
        if (vignette) {
          const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
          g *= 1.0 - e.vignetting * (dx * dx + dy * dy) / r2_max;
        }
        float* p = &v[(static_cast<std::size_t>(y) * w + x) * 3];
        for (int c = 0; c < 3; ++c) p[c] = static_cast<float>(p[c] * g * e.colour_cast[static_cast<std::size_t>(c)]);
      }
  }
  // 5-6. Shot and read noise, per value in row-major order.
  if (e.shot_gain > 0 || e.gaussian_sigma > 0) {
    ImageNoise normal(noise);
    const auto shot = static_cast<float>(e.shot_gain), read = static_cast<float>(e.gaussian_sigma);
    for (std::size_t i = 0; i < n; ++i) {
      float x = v[i];
      if (shot > 0) x += std::sqrt(shot * std::max(x, 0.0f)) * normal();
      if (read > 0) x += read * normal();
      v[i] = x;
    }
  }
  // 7. Quantise.
  for (std::size_t i = 0; i < n; ++i)
    image.rgb[i] = static_cast<std::uint8_t>(std::clamp(std::lround(v[i]), 0L, 255L));
}

CameraEffects parse_effects(const std::string& spec) {
  CameraEffects e;
  if (spec.empty() || spec == "none") return e;
  std::stringstream in(spec);
  std::string item;
  auto value = [](const std::string& key, const std::string& text) {
    try {
      std::size_t used = 0;
      const double v = std::stod(text, &used);
      if (used != text.size() || !std::isfinite(v) || v < 0) throw std::invalid_argument(text);
      return v;
    } catch (const std::exception&) {
      throw std::invalid_argument("camera effects: " + key + "='" + text + "': expected a non-negative number");
    }
  };
  while (std::getline(in, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw std::invalid_argument("camera effects: '" + item + "': expected key=value");
    const std::string key = item.substr(0, eq), text = item.substr(eq + 1);
    if (key == "gaussian_sigma") {
      e.gaussian_sigma = value(key, text);
    } else if (key == "shot_gain") {
      e.shot_gain = value(key, text);
    } else if (key == "blur_sigma") {
      e.blur_sigma = value(key, text);
    } else if (key == "exposure") {
      e.exposure = value(key, text);
    } else if (key == "vignetting") {
      e.vignetting = value(key, text);
      if (e.vignetting > 1) throw std::invalid_argument("camera effects: vignetting must be at most 1");
    } else if (key == "colour_cast") {
      std::stringstream parts(text);
      std::string p;
      std::vector<double> c;
      while (std::getline(parts, p, '/')) c.push_back(value(key, p));
      if (c.size() != 3) throw std::invalid_argument("camera effects: colour_cast='" + text + "': expected R/G/B");
      e.colour_cast = {c[0], c[1], c[2]};
    } else {
      throw std::invalid_argument("camera effects: unknown key '" + key +
                                  "' (gaussian_sigma, shot_gain, blur_sigma, exposure, vignetting, colour_cast)");
    }
  }
  return e;
}

std::string to_string(const CameraEffects& e) {
  std::string s;
  auto add = [&](const std::string& kv) { s += (s.empty() ? "" : ",") + kv; };
  if (e.gaussian_sigma != 0) add("gaussian_sigma=" + number(e.gaussian_sigma));
  if (e.shot_gain != 0) add("shot_gain=" + number(e.shot_gain));
  if (e.blur_sigma != 0) add("blur_sigma=" + number(e.blur_sigma));
  if (e.exposure != 1) add("exposure=" + number(e.exposure));
  if (e.vignetting != 0) add("vignetting=" + number(e.vignetting));
  if (e.colour_cast[0] != 1 || e.colour_cast[1] != 1 || e.colour_cast[2] != 1)
    add("colour_cast=" + number(e.colour_cast[0]) + "/" + number(e.colour_cast[1]) + "/" + number(e.colour_cast[2]));
  return s.empty() ? "none" : s;
}

}  // namespace officebot::render
