// Buffer: edits go through the GL_COPY_WRITE_BUFFER binding point, which draws never read.
#include "renderer/gl/buffer.h"

#include "renderer/gl/scoped_binding.h"

#include <stdexcept>
#include <string>

namespace sky::gl {
namespace {

auto BindCopyWrite(GLuint id) {
  return ScopedBinding(GL_COPY_WRITE_BUFFER_BINDING, id,
                       [](GLuint name) { glBindBuffer(GL_COPY_WRITE_BUFFER, name); });
}

}  // namespace

Buffer Buffer::Create(std::string_view label) {
  GLuint id = 0;
  glGenBuffers(1, &id);
  Buffer buffer;
  buffer.handle_ = Handle<DeleteBuffer>(id);
  {
    const auto bound = BindCopyWrite(id);  // the first bind creates the object
  }
  LabelObject(GL_BUFFER, id, label);
  return buffer;
}

Buffer Buffer::Create(std::string_view label, std::span<const std::byte> data, GLenum usage) {
  Buffer buffer = Create(label);
  buffer.SetData(data, usage);
  return buffer;
}

void Buffer::SetData(std::span<const std::byte> data, GLenum usage) {
  const auto bound = BindCopyWrite(id());
  glBufferData(GL_COPY_WRITE_BUFFER, static_cast<GLsizeiptr>(data.size()), data.data(), usage);
  size_bytes_ = data.size();
}

void Buffer::Allocate(std::size_t size_bytes, GLenum usage) {
  const auto bound = BindCopyWrite(id());
  glBufferData(GL_COPY_WRITE_BUFFER, static_cast<GLsizeiptr>(size_bytes), nullptr, usage);
  size_bytes_ = size_bytes;
}

void Buffer::SetSubData(std::size_t offset_bytes, std::span<const std::byte> data) {
  if (offset_bytes > size_bytes_ || data.size() > size_bytes_ - offset_bytes) {
    throw std::out_of_range("Buffer::SetSubData: " + std::to_string(data.size()) + " bytes at offset " +
                            std::to_string(offset_bytes) + " exceed the buffer's " +
                            std::to_string(size_bytes_));
  }
  const auto bound = BindCopyWrite(id());
  glBufferSubData(GL_COPY_WRITE_BUFFER, static_cast<GLintptr>(offset_bytes),
                  static_cast<GLsizeiptr>(data.size()), data.data());
}

void Buffer::Bind(GLenum target) const { glBindBuffer(target, id()); }

void Buffer::BindBase(GLenum target, GLuint index) const { glBindBufferBase(target, index, id()); }

}  // namespace sky::gl
