// The size check every render goes through before any GL allocation: the image limits
// (renderer/image_limits.h) and what the current context's driver can allocate.
#pragma once

#include <string>

namespace sky::render {

// CheckImageSize, then the current context's GL_MAX_TEXTURE_SIZE, GL_MAX_RENDERBUFFER_SIZE and
// GL_MAX_VIEWPORT_DIMS. Empty when width x height can be rendered; otherwise why not. Needs a context.
std::string CheckRenderSize(int width, int height);

}  // namespace sky::render
