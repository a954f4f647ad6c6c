#include "officebot/render/png.hpp"

#include <atomic>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace officebot::render {

namespace {

// Encodes `mat` to a temporary file beside `path` and renames it over `path`.
void write_atomic(const cv::Mat& mat, const std::filesystem::path& path) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  // Unique per process and call, so concurrent writers of one path never share a temporary.
  static std::atomic<unsigned> counter{0};
  std::filesystem::path temporary = path;
  temporary += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++) + ".png";
  bool ok = false;
  try {
    ok = cv::imwrite(temporary.string(), mat);
  } catch (const cv::Exception& e) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw std::runtime_error("write_png: " + path.string() + ": " + e.what());
  }
  if (!ok) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw std::runtime_error("write_png: " + path.string() + ": cannot write " + temporary.string());
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw std::runtime_error("write_png: " + path.string() + ": rename failed: " + error.message());
  }
}

}  // namespace

void write_png(const Image& image, const std::filesystem::path& path) {
  if (image.empty() || image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3)
    throw std::runtime_error("write_png: " + path.string() + ": empty or malformed image");
  const cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  write_atomic(bgr, path);
}

void write_png16(const std::vector<std::uint16_t>& values, int width, int height, const std::filesystem::path& path) {
  if (width <= 0 || height <= 0 || values.size() != static_cast<std::size_t>(width) * height)
    throw std::runtime_error("write_png16: " + path.string() + ": empty or malformed image");
  const cv::Mat mat(height, width, CV_16UC1, const_cast<std::uint16_t*>(values.data()));
  write_atomic(mat, path);
}

std::vector<std::uint16_t> read_png16(const std::filesystem::path& path, int& width, int& height) {
  const cv::Mat mat = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  if (mat.empty()) throw std::runtime_error("read_png16: " + path.string() + ": cannot read");
  if (mat.type() != CV_16UC1) throw std::runtime_error("read_png16: " + path.string() + ": not a 16-bit single-channel image");
  width = mat.cols;
  height = mat.rows;
  std::vector<std::uint16_t> values(static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y) {
    const auto* row = mat.ptr<std::uint16_t>(y);
    std::copy(row, row + width, values.begin() + static_cast<std::ptrdiff_t>(y) * width);
  }
  return values;
}

Image read_png(const std::filesystem::path& path) {
  const cv::Mat bgr = cv::imread(path.string(), cv::IMREAD_COLOR);
  if (bgr.empty()) throw std::runtime_error("read_png: " + path.string() + ": cannot read");
  Image image(bgr.cols, bgr.rows);
  cv::Mat rgb(bgr.rows, bgr.cols, CV_8UC3, image.rgb.data());
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return image;
}

}  // namespace officebot::render
