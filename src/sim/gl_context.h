#pragma once

#include <memory>

namespace coder {
namespace sim {

/// The headless OpenGL context a Renderer draws in. One implementation is
/// compiled in: gl_context_egl.cpp (EGL surfaceless on Mesa, the default) or
/// gl_context_osmesa.cpp (OSMesa), chosen by CMake's CODER_GL_BACKEND.
class GlContext {
 public:
  /// @throws SimError naming the call that failed and its error code.
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Makes the context current on the calling thread. @throws SimError.
  void makeCurrent() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace sim
}  // namespace coder
