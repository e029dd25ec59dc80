// UniformBuffer<T>: a uniform buffer holding one std140 block mirrored by the C++ struct T. The caller
// static_asserts T's field offsets; this checks what it can (trivially copyable, padded to 16 bytes) and,
// through Program::BindUniformBlock, that the GLSL block has T's size.
#pragma once

#include "renderer/gl/buffer.h"
#include "renderer/gl/program.h"

#include <span>
#include <string_view>
#include <type_traits>

namespace sky::gl {

template <typename T>
class UniformBuffer {
  static_assert(std::is_trivially_copyable_v<T>, "a uniform block mirror must be trivially copyable");
  static_assert(sizeof(T) % 16 == 0, "std140 pads a block to 16 bytes: pad the struct to a multiple of 16");

 public:
  UniformBuffer() noexcept = default;
  static UniformBuffer Create(std::string_view label, const T& value = T{}) {
    UniformBuffer uniform_buffer;
    uniform_buffer.buffer_ = Buffer::Create(label, std::as_bytes(std::span(&value, 1)), GL_DYNAMIC_DRAW);
    return uniform_buffer;
  }

  void Update(const T& value) { buffer_.SetSubData(0, std::as_bytes(std::span(&value, 1))); }
  // Binds the buffer to uniform binding point `binding`.
  void Bind(GLuint binding) const { buffer_.BindBase(GL_UNIFORM_BUFFER, binding); }

  const Buffer& buffer() const noexcept { return buffer_; }
  explicit operator bool() const noexcept { return static_cast<bool>(buffer_); }

 private:
  Buffer buffer_;
};

// Points `program`'s block `block` at `binding` (checking its size is sizeof(T)) and binds `uniform_buffer`
// there. Returns false when the program has no active block of that name (a variant that does not use it).
template <typename T>
bool BindUniformBlock(const Program& program, std::string_view block, GLuint binding,
                      const UniformBuffer<T>& uniform_buffer) {
  if (!program.BindUniformBlock(block, binding, sizeof(T))) return false;
  uniform_buffer.Bind(binding);
  return true;
}

}  // namespace sky::gl
