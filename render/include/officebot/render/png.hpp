#pragma once
/// \file Writing images.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "officebot/core/image.hpp"

namespace officebot::render {

/// Writes `image` as PNG atomically: to a temporary file beside `path`, then renamed over it, so
/// a reader never sees half a file. Creates missing parent folders. Throws std::runtime_error
/// naming the path if the image is empty or cannot be written.
void write_png(const Image& image, const std::filesystem::path& path);

/// Writes a single-channel 16-bit PNG (label ids, depth in millimetres), top row first,
/// atomically like write_png. Throws std::runtime_error if `values` is not width x height.
void write_png16(const std::vector<std::uint16_t>& values, int width, int height, const std::filesystem::path& path);

/// Reads a single-channel 16-bit PNG written by write_png16; throws std::runtime_error if the
/// file cannot be read or is not 16-bit single-channel.
[[nodiscard]] std::vector<std::uint16_t> read_png16(const std::filesystem::path& path, int& width, int& height);

/// Reads a PNG (or any format OpenCV reads) as RGB; throws std::runtime_error if it cannot.
[[nodiscard]] Image read_png(const std::filesystem::path& path);

}  // namespace officebot::render
