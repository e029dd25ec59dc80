// Error names, error checks and debug labels for the current GL context.
#include "renderer/gl/gl.h"

#include <algorithm>
#include <cstdio>

namespace sky::gl {

std::string ErrorName(GLenum error) {
  switch (error) {
    case GL_NO_ERROR:
      return "GL_NO_ERROR";
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    case GL_STACK_UNDERFLOW:
      return "GL_STACK_UNDERFLOW";
    case GL_STACK_OVERFLOW:
      return "GL_STACK_OVERFLOW";
    default: {
      char hex[16];
      std::snprintf(hex, sizeof hex, "0x%04X", error);
      return hex;
    }
  }
}

void CheckErrors(std::string_view where) {
  std::string names;
  // glGetError keeps returning errors until every flag is clear; a lost context can report forever.
  constexpr int kMaxErrors = 16;
  for (int i = 0; i < kMaxErrors; ++i) {
    const GLenum error = glGetError();
    if (error == GL_NO_ERROR) break;
    names += (names.empty() ? "" : ", ") + ErrorName(error);
  }
  if (!names.empty()) throw GlError(names + " after " + std::string(where));
}

bool HasDebugLabels() { return epoxy_gl_version() >= 43 || epoxy_has_gl_extension("GL_KHR_debug"); }

bool HasClipControl() { return epoxy_gl_version() >= 45 || epoxy_has_gl_extension("GL_ARB_clip_control"); }

void LabelObject(GLenum identifier, GLuint id, std::string_view label) {
  if (label.empty() || id == 0 || !HasDebugLabels()) return;
  GLint max_length = 0;
  glGetIntegerv(GL_MAX_LABEL_LENGTH, &max_length);
  const auto length =
      std::min<std::size_t>(label.size(), static_cast<std::size_t>(std::max(max_length - 1, 0)));
  glObjectLabel(identifier, id, static_cast<GLsizei>(length), label.data());
}

}  // namespace sky::gl
