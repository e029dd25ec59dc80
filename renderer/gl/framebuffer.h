// Framebuffer: a GL framebuffer object with texture colour attachments and renderbuffer attachments;
// Renderbuffer: storage that is only rendered to (depth), never sampled.
#pragma once

#include "renderer/gl/handle.h"
#include "renderer/gl/texture.h"

#include <string>
#include <string_view>

namespace sky::gl {

class Renderbuffer {
 public:
  Renderbuffer() noexcept = default;
  // internal_format: GL_DEPTH_COMPONENT24, GL_DEPTH24_STENCIL8, GL_RGBA16F, ...
  static Renderbuffer Create(std::string_view label, GLenum internal_format, int width, int height);

  GLuint id() const noexcept { return handle_.id(); }
  explicit operator bool() const noexcept { return static_cast<bool>(handle_); }
  GLenum internal_format() const noexcept { return internal_format_; }
  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }

 private:
  Handle<DeleteRenderbuffer> handle_;
  GLenum internal_format_ = 0;
  int width_ = 0;
  int height_ = 0;
};

// "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT", ... for a glCheckFramebufferStatus value.
std::string FramebufferStatusName(GLenum status);

class Framebuffer {
 public:
  // The largest colour attachment index + 1 this wrapper accepts (GL 3.3 guarantees 8).
  static constexpr int kMaxColorAttachments = 8;

  Framebuffer() noexcept = default;
  static Framebuffer Create(std::string_view label);

  // Attaches level `level` of a 2D texture as colour attachment `index` and adds it to the draw buffers.
  void AttachColor(int index, const Texture& texture, int level = 0);
  // Attaches slice `layer` of a 3D texture as colour attachment `index` and adds it to the draw buffers.
  void AttachColorLayer(int index, const Texture& texture, int layer, int level = 0);
  // Attaches a renderbuffer at `attachment` (GL_DEPTH_ATTACHMENT, GL_DEPTH_STENCIL_ATTACHMENT, ...).
  void AttachRenderbuffer(GLenum attachment, const Renderbuffer& renderbuffer);

  // glCheckFramebufferStatus.
  GLenum Status() const;
  // Throws GlError naming the label and the status unless the framebuffer is complete.
  void CheckComplete() const;

  // Binds for drawing and reading (GL_FRAMEBUFFER); the caller sets the viewport.
  void Bind() const;
  // Binds the default framebuffer (the window, or nothing for a surfaceless context).
  static void BindDefault();

  GLuint id() const noexcept { return handle_.id(); }
  explicit operator bool() const noexcept { return static_cast<bool>(handle_); }
  const std::string& label() const noexcept { return label_; }

 private:
  void CheckIndex(int index) const;
  // Draw buffers: every attached colour index, in order; read buffer: the lowest one.
  void UpdateDrawBuffers();

  Handle<DeleteFramebuffer> handle_;
  std::string label_;
  unsigned color_mask_ = 0;  // bit i: colour attachment i is attached
};

}  // namespace sky::gl
