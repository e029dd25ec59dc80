// HeadlessContext: an OpenGL 3.3+ core context without a window or X server, through EGL: a GPU's EGL
// device if the driver offers one, else Mesa's surfaceless platform, else the default display.
#pragma once

#include <stdexcept>
#include <string>

namespace sky::gl {

// No GL context could be created; what() says why, with the EGL error name.
class ContextError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class HeadlessContext {
 public:
  struct Options {
    int major = 3;
    int minor = 3;
    bool debug = false;  // EGL_CONTEXT_OPENGL_DEBUG
  };

  // Creates the context and makes it current on this thread; throws ContextError on failure.
  HeadlessContext();
  explicit HeadlessContext(const Options& options);
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;
  // Destroys the context, first releasing it if current. The EGL display stays initialized for the process
  // (other contexts share it). Destroy the context's GL objects before it.
  ~HeadlessContext();

  // Makes the context current on the calling thread.
  void MakeCurrent() const;

  const std::string& renderer() const noexcept { return renderer_; }  // GL_RENDERER
  const std::string& version() const noexcept { return version_; }    // GL_VERSION
  // The EGL platform used: "device", "surfaceless" or "default".
  const std::string& platform() const noexcept { return platform_; }

 private:
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  std::string renderer_;
  std::string version_;
  std::string platform_;
};

}  // namespace sky::gl
