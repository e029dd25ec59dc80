// Framebuffer and Renderbuffer: edits go through the draw-framebuffer binding, restored afterwards.
#include "renderer/gl/framebuffer.h"

#include "renderer/gl/scoped_binding.h"

#include <array>
#include <stdexcept>

namespace sky::gl {
namespace {

auto BindDrawScoped(GLuint id) {
  return ScopedBinding(GL_DRAW_FRAMEBUFFER_BINDING, id,
                       [](GLuint name) { glBindFramebuffer(GL_DRAW_FRAMEBUFFER, name); });
}

}  // namespace

Renderbuffer Renderbuffer::Create(std::string_view label, GLenum internal_format, int width, int height) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("renderbuffer '" + std::string(label) + "': size " + std::to_string(width) +
                                "x" + std::to_string(height) + " is not positive");
  }
  GLuint id = 0;
  glGenRenderbuffers(1, &id);
  Renderbuffer renderbuffer;
  renderbuffer.handle_ = Handle<DeleteRenderbuffer>(id);
  renderbuffer.internal_format_ = internal_format;
  renderbuffer.width_ = width;
  renderbuffer.height_ = height;
  {
    const ScopedBinding bound(GL_RENDERBUFFER_BINDING, id,
                              [](GLuint name) { glBindRenderbuffer(GL_RENDERBUFFER, name); });
    glRenderbufferStorage(GL_RENDERBUFFER, internal_format, width, height);
  }
  LabelObject(GL_RENDERBUFFER, id, label);
  return renderbuffer;
}

std::string FramebufferStatusName(GLenum status) {
  switch (status) {
    case GL_FRAMEBUFFER_COMPLETE:
      return "GL_FRAMEBUFFER_COMPLETE";
    case GL_FRAMEBUFFER_UNDEFINED:
      return "GL_FRAMEBUFFER_UNDEFINED";
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT:
      return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT:
      return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER:
      return "GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER";
    case GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER:
      return "GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER";
    case GL_FRAMEBUFFER_UNSUPPORTED:
      return "GL_FRAMEBUFFER_UNSUPPORTED";
    case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE:
      return "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE";
    case GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS:
      return "GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS";
    case 0:
      return "0 (glCheckFramebufferStatus failed)";
    default:
      return "framebuffer status " + ErrorName(status);
  }
}

Framebuffer Framebuffer::Create(std::string_view label) {
  GLuint id = 0;
  glGenFramebuffers(1, &id);
  Framebuffer framebuffer;
  framebuffer.handle_ = Handle<DeleteFramebuffer>(id);
  framebuffer.label_ = label;
  {
    const auto bound = BindDrawScoped(id);  // the first bind creates the object
  }
  LabelObject(GL_FRAMEBUFFER, id, label);
  return framebuffer;
}

void Framebuffer::AttachColor(int index, const Texture& texture, int level) {
  CheckIndex(index);
  if (texture.target() != GL_TEXTURE_2D) {
    throw std::invalid_argument("framebuffer '" + label_ +
                                "': AttachColor takes a 2D texture; use AttachColorLayer");
  }
  const auto bound = BindDrawScoped(id());
  glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(index),
                         GL_TEXTURE_2D, texture.id(), level);
  color_mask_ |= 1u << index;
  UpdateDrawBuffers();
}

void Framebuffer::AttachColorLayer(int index, const Texture& texture, int layer, int level) {
  CheckIndex(index);
  if (layer < 0 || layer >= texture.depth()) {
    throw std::out_of_range("framebuffer '" + label_ + "': layer " + std::to_string(layer) +
                            " of a texture with " + std::to_string(texture.depth()) + " layers");
  }
  const auto bound = BindDrawScoped(id());
  glFramebufferTextureLayer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(index),
                            texture.id(), level, layer);
  color_mask_ |= 1u << index;
  UpdateDrawBuffers();
}

void Framebuffer::AttachRenderbuffer(GLenum attachment, const Renderbuffer& renderbuffer) {
  const auto bound = BindDrawScoped(id());
  glFramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, attachment, GL_RENDERBUFFER, renderbuffer.id());
  const GLenum first_color = GL_COLOR_ATTACHMENT0;
  if (attachment >= first_color && attachment < first_color + kMaxColorAttachments) {
    color_mask_ |= 1u << (attachment - first_color);
    UpdateDrawBuffers();
  }
}

GLenum Framebuffer::Status() const {
  const auto bound = BindDrawScoped(id());
  return glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER);
}

void Framebuffer::CheckComplete() const {
  const GLenum status = Status();
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw GlError("framebuffer '" + label_ + "' is incomplete: " + FramebufferStatusName(status));
  }
}

void Framebuffer::Bind() const { glBindFramebuffer(GL_FRAMEBUFFER, id()); }

void Framebuffer::BindDefault() { glBindFramebuffer(GL_FRAMEBUFFER, 0); }

void Framebuffer::CheckIndex(int index) const {
  if (index < 0 || index >= kMaxColorAttachments) {
    throw std::out_of_range("framebuffer '" + label_ + "': colour attachment " + std::to_string(index) +
                            " is outside [0, " + std::to_string(kMaxColorAttachments) + ")");
  }
}

void Framebuffer::UpdateDrawBuffers() {
  std::array<GLenum, kMaxColorAttachments> buffers{};
  GLsizei count = 0;
  GLenum read_buffer = GL_NONE;
  for (int i = 0; i < kMaxColorAttachments; ++i) {
    const bool attached = (color_mask_ >> i) & 1u;
    const GLenum attachment = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i);
    if (attached && read_buffer == GL_NONE) read_buffer = attachment;
    if (attached) count = i + 1;
    buffers[static_cast<std::size_t>(i)] = attached ? attachment : GL_NONE;
  }
  // The caller has this framebuffer bound for drawing; the read buffer is per framebuffer, so bind it to read
  // too.
  glDrawBuffers(count, buffers.data());
  const ScopedBinding read(GL_READ_FRAMEBUFFER_BINDING, id(),
                           [](GLuint name) { glBindFramebuffer(GL_READ_FRAMEBUFFER, name); });
  glReadBuffer(read_buffer);
}

}  // namespace sky::gl
