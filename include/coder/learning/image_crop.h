#pragma once

#include <cstdint>
#include <random>

namespace coder {
namespace learning {

/// Crops of uint8 image batches (N x C x H x W), done before conversion to
/// float so that only the kept pixels are ever converted.
class ImageCrop {
 public:
  /// Independent random `out` x `out` window per sample, the same for all
  /// channels of a sample. @throws InvalidInput when out > height or width.
  static void random(const std::uint8_t* src, int n, int channels, int height, int width, int out,
                     std::mt19937_64* rng, std::uint8_t* dst);

  /// The central `out` x `out` window (deterministic), for acting and evaluation.
  static void center(const std::uint8_t* src, int n, int channels, int height, int width, int out,
                     std::uint8_t* dst);

  /// Copies the window at (top, left) of every sample.
  static void window(const std::uint8_t* src, int channels, int height, int width, int out, int top,
                     int left, std::uint8_t* dst);
};

}  // namespace learning
}  // namespace coder
