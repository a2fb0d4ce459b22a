#include "coder/sim/renderer.h"

#include <GL/gl.h>

#include <cstdlib>
#include <sstream>
#include <string>

#include "coder/sim/mujoco_model.h"
#include "gl_context.h"

namespace coder {
namespace sim {

namespace {

void checkGl(const char* what) {
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    std::ostringstream msg;
    msg << "OpenGL error 0x" << std::hex << error << " after " << what;
    throw SimError(msg.str());
  }
}

}  // namespace

Renderer::Renderer(const mjModel* model, int width, int height, bool shadows)
    : gl_(std::make_unique<GlContext>()), width_(width), height_(height) {
  if (model->vis.global.offwidth < 2 * width || model->vis.global.offheight < height) {
    throw SimError("model offscreen buffer " + std::to_string(model->vis.global.offwidth) + "x" +
                   std::to_string(model->vis.global.offheight) + " is smaller than two " +
                   std::to_string(width) + "x" + std::to_string(height) + " cameras");
  }
  mjv_defaultScene(&scene_);
  mjv_defaultOption(&option_);
  mjr_defaultContext(&context_);
  mjv_defaultCamera(&camera_);
  mjv_makeScene(model, &scene_, 2000);
  mjr_makeContext(model, &context_, mjFONTSCALE_100);
  checkGl("mjr_makeContext");
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN) {
    throw SimError("MuJoCo could not select its offscreen framebuffer");
  }
  scene_.flags[mjRND_SHADOW] = shadows ? 1 : 0;
  scene_.flags[mjRND_REFLECTION] = 0;
  scene_.flags[mjRND_SKYBOX] = 0;
  camera_.type = mjCAMERA_FIXED;
  rgb_.resize(static_cast<std::size_t>(3) * 2 * width * height);
}

Renderer::~Renderer() {
  // MuJoCo frees its GL objects in the current context: make it ours.
  try {
    gl_->makeCurrent();
  } catch (const SimError&) {
    // Nothing to free into; the context is gone with its objects.
  }
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

void Renderer::render(const mjModel* model, mjData* data, int camera_a, int camera_b,
                      std::vector<std::uint8_t>* out) {
  gl_->makeCurrent();
  const int cameras[2] = {camera_a, camera_b};
  for (int i = 0; i < 2; ++i) {
    camera_.fixedcamid = cameras[i];
    if (i == 0) {
      mjv_updateScene(model, data, &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
    } else {
      // Same geoms and lights; only the viewpoint changes.
      mjv_updateCamera(model, data, &camera_, &scene_);
    }
    mjr_render({i * width_, 0, width_, height_}, &scene_, &context_);
  }
  mjr_readPixels(rgb_.data(), nullptr, {0, 0, 2 * width_, height_}, &context_);
  checkGl("mjr_readPixels");
  // rgb_ is interleaved, bottom row first; out is channel-major, top row first.
  const std::size_t plane = static_cast<std::size_t>(width_) * height_;
  out->resize(6 * plane);
  const int row_pixels = 2 * width_;
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* src_row =
        rgb_.data() + static_cast<std::size_t>(3) * row_pixels * (height_ - 1 - y);
    for (int cam = 0; cam < 2; ++cam) {
      const std::uint8_t* src = src_row + static_cast<std::size_t>(3) * cam * width_;
      std::uint8_t* r = out->data() + (3 * cam) * plane + static_cast<std::size_t>(y) * width_;
      std::uint8_t* g = r + plane;
      std::uint8_t* b = g + plane;
      for (int x = 0; x < width_; ++x) {
        r[x] = src[3 * x];
        g[x] = src[3 * x + 1];
        b[x] = src[3 * x + 2];
      }
    }
  }
}

}  // namespace sim
}  // namespace coder
