#pragma once
/// \file Writing images.
#include <filesystem>

#include "officebot/core/image.hpp"

namespace officebot::render {

/// Writes `image` as PNG atomically: to a temporary file beside `path`, then renamed over it, so
/// a reader never sees half a file. Creates missing parent folders. Throws std::runtime_error
/// naming the path if the image is empty or cannot be written.
void write_png(const Image& image, const std::filesystem::path& path);

/// Reads a PNG (or any format OpenCV reads) as RGB; throws std::runtime_error if it cannot.
[[nodiscard]] Image read_png(const std::filesystem::path& path);

}  // namespace officebot::render
