// Readback through glReadPixels and glGetTexImage, into client memory with pack state made tight.
#include "renderer/gl/readback.h"

#include "renderer/gl/scoped_binding.h"

#include <stdexcept>
#include <string>

namespace sky::gl {
namespace {

constexpr std::size_t kRgba = 4;

// Client-memory packing for the length of a scope: no pack buffer, 4-byte alignment, no row length.
class TightPacking {
 public:
  TightPacking()
      : buffer_(GL_PIXEL_PACK_BUFFER_BINDING, 0,
                [](GLuint name) { glBindBuffer(GL_PIXEL_PACK_BUFFER, name); }) {
    glGetIntegerv(GL_PACK_ALIGNMENT, &alignment_);
    glGetIntegerv(GL_PACK_ROW_LENGTH, &row_length_);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  }
  TightPacking(const TightPacking&) = delete;
  TightPacking& operator=(const TightPacking&) = delete;
  ~TightPacking() {
    glPixelStorei(GL_PACK_ALIGNMENT, alignment_);
    glPixelStorei(GL_PACK_ROW_LENGTH, row_length_);
  }

 private:
  ScopedBinding<void (*)(GLuint)> buffer_;
  GLint alignment_ = 4;
  GLint row_length_ = 0;
};

}  // namespace

std::vector<float> ReadPixelsRgba(const Framebuffer& framebuffer, int attachment, int x, int y, int width,
                                  int height) {
  if (width <= 0 || height <= 0 || attachment < 0 || attachment >= Framebuffer::kMaxColorAttachments) {
    throw std::invalid_argument("ReadPixelsRgba: attachment " + std::to_string(attachment) + ", size " +
                                std::to_string(width) + "x" + std::to_string(height));
  }
  std::vector<float> pixels(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * kRgba);
  const TightPacking packing;
  const ScopedBinding read(GL_READ_FRAMEBUFFER_BINDING, framebuffer.id(),
                           [](GLuint name) { glBindFramebuffer(GL_READ_FRAMEBUFFER, name); });
  GLint read_buffer = GL_NONE;
  glGetIntegerv(GL_READ_BUFFER, &read_buffer);
  glReadBuffer(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(attachment));
  glReadPixels(x, y, width, height, GL_RGBA, GL_FLOAT, pixels.data());
  glReadBuffer(static_cast<GLenum>(read_buffer));
  return pixels;
}

std::vector<float> ReadTextureRgba(const Texture& texture) {
  std::vector<float> texels(static_cast<std::size_t>(texture.width()) *
                            static_cast<std::size_t>(texture.height()) *
                            static_cast<std::size_t>(texture.depth()) * kRgba);
  const TightPacking packing;
  const GLenum target = texture.target();
  const ScopedBinding bound(target == GL_TEXTURE_3D ? GL_TEXTURE_BINDING_3D : GL_TEXTURE_BINDING_2D,
                            texture.id(), [target](GLuint name) { glBindTexture(target, name); });
  glGetTexImage(target, 0, GL_RGBA, GL_FLOAT, texels.data());
  return texels;
}

}  // namespace sky::gl
