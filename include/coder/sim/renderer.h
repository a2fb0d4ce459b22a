#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace coder {
namespace sim {

class GlContext;

/// Headless rendering of two MuJoCo cameras into one offscreen buffer with a
/// single readback, on an EGL surfaceless context (Mesa), or on OSMesa in a
/// build with -DCODER_GL_BACKEND=OSMesa (for machines without Mesa's EGL; a
/// binary links one of the two, never both). Every EGL, OSMesa and GL failure
/// throws SimError with its code.
class Renderer {
 public:
  /// `width` x `height` per camera; the model's offscreen buffer must be at
  /// least 2 * width x height (the scene builder sets it).
  Renderer(const mjModel* model, int width, int height, bool shadows);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders cameras `camera_a` and `camera_b` and writes them stacked on
  /// channels, channel-major (6 x height x width, rows top-down) into `out`.
  void render(const mjModel* model, mjData* data, int camera_a, int camera_b,
              std::vector<std::uint8_t>* out);

 private:
  std::unique_ptr<GlContext> gl_;
  mjvScene scene_;
  mjvOption option_;
  mjrContext context_;
  mjvCamera camera_;
  int width_;
  int height_;
  std::vector<std::uint8_t> rgb_;
};

}  // namespace sim
}  // namespace coder
