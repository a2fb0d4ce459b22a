#include "coder/learning/image_crop.h"

#include <cstring>
#include <string>

#include "coder/core/error.h"

namespace coder {
namespace learning {

namespace {

void checkSize(int height, int width, int out) {
  if (out < 1 || out > height || out > width) {
    throw InvalidInput("crop: window " + std::to_string(out) + " px does not fit images of " +
                       std::to_string(height) + " x " + std::to_string(width) + " px");
  }
}

}  // namespace

void ImageCrop::window(const std::uint8_t* src, int channels, int height, int width, int out,
                       int top, int left, std::uint8_t* dst) {
  for (int c = 0; c < channels; ++c) {
    const std::uint8_t* plane = src + static_cast<std::size_t>(c) * height * width;
    for (int y = 0; y < out; ++y) {
      std::memcpy(dst, plane + static_cast<std::size_t>(top + y) * width + left,
                  static_cast<std::size_t>(out));
      dst += out;
    }
  }
}

void ImageCrop::random(const std::uint8_t* src, int n, int channels, int height, int width, int out,
                       std::mt19937_64* rng, std::uint8_t* dst) {
  checkSize(height, width, out);
  std::uniform_int_distribution<int> rows(0, height - out);
  std::uniform_int_distribution<int> cols(0, width - out);
  const std::size_t in_bytes = static_cast<std::size_t>(channels) * height * width;
  const std::size_t out_bytes = static_cast<std::size_t>(channels) * out * out;
  for (int i = 0; i < n; ++i) {
    const int top = rows(*rng);
    const int left = cols(*rng);
    window(src + i * in_bytes, channels, height, width, out, top, left, dst + i * out_bytes);
  }
}

void ImageCrop::center(const std::uint8_t* src, int n, int channels, int height, int width, int out,
                       std::uint8_t* dst) {
  checkSize(height, width, out);
  const std::size_t in_bytes = static_cast<std::size_t>(channels) * height * width;
  const std::size_t out_bytes = static_cast<std::size_t>(channels) * out * out;
  for (int i = 0; i < n; ++i) {
    window(src + i * in_bytes, channels, height, width, out, (height - out) / 2, (width - out) / 2,
           dst + i * out_bytes);
  }
}

}  // namespace learning
}  // namespace coder
