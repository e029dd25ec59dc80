// Handle<kDelete>: sole owner of one GL object name, deleted with kDelete(name) when the handle dies.
// Move-only, empty (name 0) when default-constructed or moved from. The typed wrappers (Buffer, Texture, ...)
// create the object and hold one of these.
#pragma once

#include "renderer/gl/gl.h"

#include <utility>

namespace sky::gl {

template <void (*kDelete)(GLuint)>
class Handle {
 public:
  Handle() noexcept = default;
  explicit Handle(GLuint id) noexcept : id_(id) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      Reset();
      id_ = std::exchange(other.id_, 0);
    }
    return *this;
  }
  ~Handle() { Reset(); }

  GLuint id() const noexcept { return id_; }
  explicit operator bool() const noexcept { return id_ != 0; }

  // Gives up ownership without deleting; the handle becomes empty.
  GLuint Release() noexcept { return std::exchange(id_, 0); }
  // Deletes the object now (the GL context must be current); the handle becomes empty.
  void Reset() noexcept {
    if (id_ != 0) kDelete(std::exchange(id_, 0));
  }

 private:
  GLuint id_ = 0;
};

// The deleters of each object kind, as functions so they can be template arguments.
inline void DeleteBuffer(GLuint id) { glDeleteBuffers(1, &id); }
inline void DeleteVertexArray(GLuint id) { glDeleteVertexArrays(1, &id); }
inline void DeleteTexture(GLuint id) { glDeleteTextures(1, &id); }
inline void DeleteFramebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }
inline void DeleteRenderbuffer(GLuint id) { glDeleteRenderbuffers(1, &id); }
inline void DeleteQuery(GLuint id) { glDeleteQueries(1, &id); }
inline void DeleteShader(GLuint id) { glDeleteShader(id); }
inline void DeleteProgram(GLuint id) { glDeleteProgram(id); }

}  // namespace sky::gl
