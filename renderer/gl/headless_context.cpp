// HeadlessContext: EGL display selection (device, surfaceless, default), a surfaceless 3.3+ core context,
// and the reasons each platform failed when none works. libepoxy dispatches both EGL and GL. The display is
// never eglTerminate'd: it is one per process and shared with any other EGL user, whose contexts
// eglTerminate would end; it is torn down at exit (and Mesa's driver stays loaded until then).
#include "renderer/gl/headless_context.h"

#include <epoxy/egl.h>

#include "renderer/gl/gl.h"

#include <cstdio>
#include <vector>

namespace sky::gl {
namespace {

std::string EglErrorName(EGLint error) {
  switch (error) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE:
      return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP:
      return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW:
      return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST:
      return "EGL_CONTEXT_LOST";
    default: {
      char hex[16];
      std::snprintf(hex, sizeof hex, "0x%04X", static_cast<unsigned>(error));
      return hex;
    }
  }
}

std::string Failed(const char* call) { return std::string(call) + " failed: " + EglErrorName(eglGetError()); }

bool HasClientExtension(const char* name) {
  const char* extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (extensions == nullptr) {
    eglGetError();  // EGL_BAD_DISPLAY without EGL_EXT_client_extensions; not an error worth keeping
    return false;
  }
  return epoxy_extension_in_string(extensions, name);
}

struct Candidate {
  std::string platform;
  EGLDisplay display;
};

// The displays to try, best first: real GPU devices (not Mesa's software device), surfaceless, default.
std::vector<Candidate> CandidateDisplays(std::string& reasons) {
  std::vector<Candidate> candidates;
  const bool has_platform_base = HasClientExtension("EGL_EXT_platform_base");
  if (has_platform_base && HasClientExtension("EGL_EXT_platform_device") &&
      (HasClientExtension("EGL_EXT_device_enumeration") || HasClientExtension("EGL_EXT_device_base"))) {
    constexpr EGLint kMaxDevices = 16;
    EGLDeviceEXT devices[kMaxDevices];
    EGLint count = 0;
    if (eglQueryDevicesEXT(kMaxDevices, devices, &count)) {
      for (EGLint i = 0; i < count; ++i) {
        const char* extensions = eglQueryDeviceStringEXT(devices[i], EGL_EXTENSIONS);
        if (extensions != nullptr && epoxy_extension_in_string(extensions, "EGL_MESA_device_software"))
          continue;
        const EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        if (display != EGL_NO_DISPLAY) candidates.push_back({"device", display});
      }
    } else {
      reasons += "device: " + Failed("eglQueryDevicesEXT") + "; ";
    }
  }
  if (has_platform_base && HasClientExtension("EGL_MESA_platform_surfaceless")) {
    const EGLDisplay display =
        eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display != EGL_NO_DISPLAY) {
      candidates.push_back({"surfaceless", display});
    } else {
      reasons += "surfaceless: " + Failed("eglGetPlatformDisplayEXT") + "; ";
    }
  }
  const EGLDisplay display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (display != EGL_NO_DISPLAY) {
    candidates.push_back({"default", display});
  } else {
    reasons += "default: " + Failed("eglGetDisplay") + "; ";
  }
  return candidates;
}

// Creates a context on an initialized display and makes it current; nullptr and `reason` on failure.
EGLContext CreateOn(EGLDisplay display, const HeadlessContext::Options& options, std::string& reason) {
  if (!epoxy_has_egl_extension(display, "EGL_KHR_surfaceless_context")) {
    reason = "no EGL_KHR_surfaceless_context";
    return EGL_NO_CONTEXT;
  }
  if (epoxy_egl_version(display) < 15 && !epoxy_has_egl_extension(display, "EGL_KHR_create_context")) {
    reason = "neither EGL 1.5 nor EGL_KHR_create_context, so no core profile can be asked for";
    return EGL_NO_CONTEXT;
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    reason = Failed("eglBindAPI(EGL_OPENGL_API)");
    return EGL_NO_CONTEXT;
  }
  const EGLint config_attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                      EGL_NONE};
  EGLConfig config = nullptr;
  EGLint config_count = 0;
  if (!eglChooseConfig(display, config_attributes, &config, 1, &config_count)) {
    reason = Failed("eglChooseConfig");
    return EGL_NO_CONTEXT;
  }
  if (config_count == 0) {
    if (!epoxy_has_egl_extension(display, "EGL_KHR_no_config_context")) {
      reason = "no EGL config renders OpenGL";
      return EGL_NO_CONTEXT;
    }
    config = EGL_NO_CONFIG_KHR;
  }
  const EGLint context_attributes[] = {
      EGL_CONTEXT_MAJOR_VERSION_KHR,
      options.major,
      EGL_CONTEXT_MINOR_VERSION_KHR,
      options.minor,
      EGL_CONTEXT_OPENGL_PROFILE_MASK_KHR,
      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT_KHR,
      EGL_CONTEXT_FLAGS_KHR,
      options.debug ? EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR : 0,
      EGL_NONE,
  };
  const EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attributes);
  if (context == EGL_NO_CONTEXT) {
    reason = "eglCreateContext(OpenGL " + std::to_string(options.major) + "." +
             std::to_string(options.minor) + " core) failed: " + EglErrorName(eglGetError());
    return EGL_NO_CONTEXT;
  }
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    reason = Failed("eglMakeCurrent");
    eglDestroyContext(display, context);
    return EGL_NO_CONTEXT;
  }
  GLint major = 0;
  GLint minor = 0;
  GLint profile = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  if (major * 10 + minor < options.major * 10 + options.minor ||
      (profile & GL_CONTEXT_CORE_PROFILE_BIT) == 0) {
    reason = "the context is OpenGL " + std::to_string(major) + "." + std::to_string(minor) +
             ((profile & GL_CONTEXT_CORE_PROFILE_BIT) != 0 ? " core" : " (not core)");
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display, context);
    return EGL_NO_CONTEXT;
  }
  return context;
}

std::string GlString(GLenum name) {
  const auto* text = reinterpret_cast<const char*>(glGetString(name));
  return text != nullptr ? text : "";
}

}  // namespace

HeadlessContext::HeadlessContext() : HeadlessContext(Options{}) {}

HeadlessContext::HeadlessContext(const Options& options) {
  std::string reasons;
  for (const Candidate& candidate : CandidateDisplays(reasons)) {
    std::string reason;
    EGLint major = 0;
    EGLint minor = 0;
    // Initializing an initialized display does nothing, so contexts share it.
    if (eglInitialize(candidate.display, &major, &minor)) {
      const EGLContext context = CreateOn(candidate.display, options, reason);
      if (context != EGL_NO_CONTEXT) {
        display_ = candidate.display;
        context_ = context;
        platform_ = candidate.platform;
        renderer_ = GlString(GL_RENDERER);
        version_ = GlString(GL_VERSION);
        return;
      }
    } else {
      reason = Failed("eglInitialize");
    }
    reasons += candidate.platform + ": " + reason + "; ";
  }
  if (reasons.size() >= 2) reasons.resize(reasons.size() - 2);
  throw ContextError("no OpenGL " + std::to_string(options.major) + "." + std::to_string(options.minor) +
                     " core context could be created through EGL (" +
                     (reasons.empty() ? "no EGL display" : reasons) + ")");
}

HeadlessContext::~HeadlessContext() {
  if (eglGetCurrentContext() == context_)
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display_, context_);
}

void HeadlessContext::MakeCurrent() const {
  if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
    throw ContextError("could not make the headless GL context current: " + Failed("eglMakeCurrent"));
  }
}

}  // namespace sky::gl
