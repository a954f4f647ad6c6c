#pragma once
/// \file Seeded image effects of a real camera, applied to a rendered frame so that a detector
/// can be tested against them (docs/perception-datasets.md). Pure CPU (OpenCV for the blur).
///
/// Applied in the order light passes through a camera, on each channel value I in 8-bit levels:
///   1. blur:        I <- GaussianBlur(I, blur_sigma)                 (optics, defocus)
///   2. vignetting:  I <- I * (1 - vignetting * r^2)                  r = distance from the centre / half the diagonal
///   3. exposure:    I <- I * exposure                                (exposure time, analogue gain)
///   4. colour cast: I_c <- I_c * colour_cast[c]                      (white-balance error)
///   5. shot noise:  I <- I + sqrt(shot_gain * max(I, 0)) * N(0, 1)   (photon noise: variance proportional to the signal)
///   6. read noise:  I <- I + gaussian_sigma * N(0, 1)                (signal-independent)
///   7. quantise:    round to the nearest level, clip to [0, 255]
/// A neutral parameter skips its stage, so CameraEffects{} leaves a frame byte-identical.
#include <array>
#include <cstdint>
#include <string>

#include "officebot/core/image.hpp"
#include "officebot/core/rng.hpp"

namespace officebot::render {

struct CameraEffects {
  double gaussian_sigma = 0;  ///< additive read noise, standard deviation in 8-bit levels (typical 1-8)
  double shot_gain = 0;       ///< shot noise: variance = shot_gain * level, levels^2 (typical 0.1-2; 1 = 1 level per electron)
  double blur_sigma = 0;      ///< Gaussian blur, standard deviation in pixels (typical 0.5-1.5)
  double exposure = 1;        ///< multiplies every value (0.5 = one stop darker, 2 = one stop brighter)
  double vignetting = 0;      ///< fraction of light lost in the image corners, falling off as r^2 (typical 0.1-0.5)
  std::array<double, 3> colour_cast{1, 1, 1};  ///< per-channel gains R, G, B (e.g. 1.1, 1, 0.9: warm)

  [[nodiscard]] bool is_identity() const;
  friend bool operator==(const CameraEffects&, const CameraEffects&) = default;
};

/// Applies `effects` to `image` in place, drawing the noise from `noise` (row-major, per pixel
/// R, G, B; shot then read noise). Throws std::invalid_argument for a negative or non-finite
/// parameter.
void apply_effects(const CameraEffects& effects, Image& image, Rng& noise);

/// The noise stream of one frame: a function of the seed, the frame's index and the effect
/// level's name only (never of the order frames are made in or of the thread making them).
[[nodiscard]] Rng effects_stream(std::uint64_t seed, std::uint64_t frame_index, const std::string& level = {});

/// Parses "key=value,key=value" with the keys of CameraEffects (gaussian_sigma, shot_gain,
/// blur_sigma, exposure, vignetting, colour_cast=R/G/B); "" or "none" is no effect. Throws
/// std::invalid_argument naming the bad key or value.
[[nodiscard]] CameraEffects parse_effects(const std::string& spec);
/// The inverse of parse_effects: only the non-neutral keys, in the order above; "none" if none.
[[nodiscard]] std::string to_string(const CameraEffects& effects);

}  // namespace officebot::render
