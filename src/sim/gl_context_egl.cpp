#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdlib>
#include <sstream>
#include <string>

#include "coder/sim/mujoco_model.h"
#include "gl_context.h"

namespace coder {
namespace sim {

namespace {

std::string eglError(const char* call) {
  std::ostringstream msg;
  msg << "EGL " << call << " failed with error 0x" << std::hex << eglGetError()
      << " (headless rendering needs Mesa's EGL: libegl-mesa0; or build with "
         "-DCODER_GL_BACKEND=OSMesa)";
  return msg.str();
}

// The display is shared by every context of the process and never
// terminated: eglTerminate would invalidate the other renderers' contexts.
EGLDisplay sharedDisplay() {
  static const EGLDisplay kDisplay = [] {
    // llvmpipe: rasterise in the calling thread. Its worker threads cost more
    // than they save on 100 x 100 images (1.10 vs 1.37 ms for two cameras).
    setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_platform_display == nullptr) {
      throw SimError("EGL has no eglGetPlatformDisplayEXT (EGL_EXT_platform_base)");
    }
    EGLDisplay d =
        get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d == EGL_NO_DISPLAY) {
      throw SimError(eglError("eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA)"));
    }
    EGLint major = 0;
    EGLint minor = 0;
    if (eglInitialize(d, &major, &minor) != EGL_TRUE) {
      throw SimError(eglError("eglInitialize"));
    }
    return d;
  }();
  return kDisplay;
}

}  // namespace

struct GlContext::State {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
};

GlContext::GlContext() : state_(std::make_unique<State>()) {
  state_->display = sharedDisplay();
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
    throw SimError(eglError("eglBindAPI(EGL_OPENGL_API)"));
  }
  // MuJoCo renders into its own framebuffer object, so the context needs no
  // surface; a pbuffer-capable config is taken when there is one.
  const EGLint attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                               EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (eglChooseConfig(state_->display, attributes, &config, 1, &count) != EGL_TRUE || count < 1) {
    config = nullptr;  // EGL_KHR_no_config_context
  }
  state_->context = eglCreateContext(state_->display, config, EGL_NO_CONTEXT, nullptr);
  if (state_->context == EGL_NO_CONTEXT) {
    throw SimError(eglError("eglCreateContext"));
  }
  makeCurrent();
}

GlContext::~GlContext() {
  if (state_->context != EGL_NO_CONTEXT) {
    eglMakeCurrent(state_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(state_->display, state_->context);
  }
}

void GlContext::makeCurrent() const {
  if (eglMakeCurrent(state_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, state_->context) !=
      EGL_TRUE) {
    throw SimError(eglError("eglMakeCurrent"));
  }
}

}  // namespace sim
}  // namespace coder
