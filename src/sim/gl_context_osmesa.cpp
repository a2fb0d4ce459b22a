#include <GL/osmesa.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "coder/sim/mujoco_model.h"
#include "gl_context.h"

namespace coder {
namespace sim {

namespace {

// MuJoCo draws into its own framebuffer object; the buffer OSMesa needs for
// its default framebuffer is only a placeholder.
constexpr int kPlaceholderSide = 8;  // [px]

}  // namespace

struct GlContext::State {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> placeholder;
};

GlContext::GlContext() : state_(std::make_unique<State>()) {
  // llvmpipe: rasterise in the calling thread (see gl_context_egl.cpp).
  setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            8,
                            OSMESA_PROFILE,
                            OSMESA_COMPAT_PROFILE,
                            0};
  state_->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (state_->context == nullptr) {
    throw SimError(
        "OSMesaCreateContextAttribs(RGBA, depth 24, stencil 8, compatibility profile) failed "
        "(headless rendering through OSMesa needs libosmesa6)");
  }
  state_->placeholder.assign(static_cast<std::size_t>(4) * kPlaceholderSide * kPlaceholderSide, 0);
  makeCurrent();
}

GlContext::~GlContext() {
  if (state_->context != nullptr) {
    OSMesaDestroyContext(state_->context);
  }
}

void GlContext::makeCurrent() const {
  if (OSMesaMakeCurrent(state_->context, state_->placeholder.data(), GL_UNSIGNED_BYTE,
                        kPlaceholderSide, kPlaceholderSide) != GL_TRUE) {
    throw SimError("OSMesaMakeCurrent failed");
  }
}

}  // namespace sim
}  // namespace coder
