// The one header through which sky::gl and its users reach OpenGL (libepoxy), plus error and label helpers.
// Targets OpenGL 3.3 core; newer features are used only after a runtime check.
#pragma once

#include <epoxy/gl.h>

#include <stdexcept>
#include <string>
#include <string_view>

namespace sky::gl {

// A GL failure a caller cannot recover from (a GL error, an incomplete framebuffer, a bad shader at
// start-up).
class GlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "GL_INVALID_OPERATION" for GL_INVALID_OPERATION, "0x1234" for an unknown code.
std::string ErrorName(GLenum error);

// Drains glGetError; throws GlError naming every pending error and `where` if there was one.
void CheckErrors(std::string_view where);

// True when the current context offers glObjectLabel (GL 4.3 or GL_KHR_debug).
bool HasDebugLabels();

// True when the current context offers glClipControl (GL 4.5 or GL_ARB_clip_control): reversed-Z depth.
bool HasClipControl();

// Labels `id` for debuggers (identifier: GL_BUFFER, GL_TEXTURE, ...) when HasDebugLabels(); else does
// nothing. The object must already exist, i.e. have been bound once.
void LabelObject(GLenum identifier, GLuint id, std::string_view label);

}  // namespace sky::gl
