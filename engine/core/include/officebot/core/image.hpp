#pragma once
/// \file An 8-bit RGB image, the currency between the camera port, perception and figures.
#include <cstdint>
#include <vector>

namespace officebot {

struct Image {
  int width = 0;
  int height = 0;
  /// Row-major RGB, 3 bytes per pixel, top row first.
  std::vector<std::uint8_t> rgb;

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 0) {}
  [[nodiscard]] bool empty() const { return width == 0 || height == 0; }
  [[nodiscard]] const std::uint8_t* at(int x, int y) const { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
  [[nodiscard]] std::uint8_t* at(int x, int y) { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
};

}  // namespace officebot
