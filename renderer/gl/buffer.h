// Buffer: a GL buffer object (vertex data, uniform blocks, pixel transfers), sized and filled from bytes.
#pragma once

#include "renderer/gl/handle.h"

#include <cstddef>
#include <span>
#include <string_view>

namespace sky::gl {

class Buffer {
 public:
  Buffer() noexcept = default;
  // An existing, empty (size 0) buffer.
  static Buffer Create(std::string_view label);
  // A buffer holding a copy of `data`; usage as glBufferData's (GL_STATIC_DRAW, GL_DYNAMIC_DRAW, ...).
  static Buffer Create(std::string_view label, std::span<const std::byte> data, GLenum usage);

  // Replaces the storage with a copy of `data`.
  void SetData(std::span<const std::byte> data, GLenum usage);
  // Replaces the storage with `size_bytes` undefined bytes.
  void Allocate(std::size_t size_bytes, GLenum usage);
  // Overwrites [offset, offset + data.size()) in place; throws std::out_of_range past the end.
  void SetSubData(std::size_t offset_bytes, std::span<const std::byte> data);

  // glBindBuffer(target, this).
  void Bind(GLenum target) const;
  // glBindBufferBase(target, index, this): for GL_UNIFORM_BUFFER binding points.
  void BindBase(GLenum target, GLuint index) const;

  GLuint id() const noexcept { return handle_.id(); }
  explicit operator bool() const noexcept { return static_cast<bool>(handle_); }
  std::size_t size_bytes() const noexcept { return size_bytes_; }

 private:
  Handle<DeleteBuffer> handle_;
  std::size_t size_bytes_ = 0;
};

}  // namespace sky::gl
