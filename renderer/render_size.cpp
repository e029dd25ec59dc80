// The render size check (renderer/render_size.h).
#include "renderer/render_size.h"

#include <algorithm>

#include "renderer/gl/gl.h"
#include "renderer/image_limits.h"

namespace sky::render {

std::string CheckRenderSize(int width, int height) {
  if (std::string error = CheckImageSize(width, height); !error.empty()) return error;
  GLint texture = 0;
  GLint renderbuffer = 0;
  GLint viewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &texture);
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbuffer);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
  const GLint most = std::min({texture, renderbuffer, viewport[0], viewport[1]});
  if (width > most || height > most) {
    return "image size " + std::to_string(width) + "x" + std::to_string(height) +
           ": this OpenGL driver renders at most " + std::to_string(most) +
           " pixels a side (GL_MAX_TEXTURE_SIZE, GL_MAX_RENDERBUFFER_SIZE, GL_MAX_VIEWPORT_DIMS)";
  }
  return {};
}

}  // namespace sky::render
