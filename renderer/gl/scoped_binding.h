// ScopedBinding: binds an object for the length of a scope and restores what was bound before.
// GL 3.3 has no direct state access, so the wrappers edit objects through a binding this way.
#pragma once

#include "renderer/gl/gl.h"

namespace sky::gl {

template <typename Bind>
class ScopedBinding {
 public:
  // binding_query: the glGet enum of the binding point (GL_TEXTURE_BINDING_2D, ...); bind(name) binds it.
  ScopedBinding(GLenum binding_query, GLuint id, Bind bind) : bind_(bind) {
    glGetIntegerv(binding_query, &previous_);
    bind_(id);
  }
  ScopedBinding(const ScopedBinding&) = delete;
  ScopedBinding& operator=(const ScopedBinding&) = delete;
  ~ScopedBinding() { bind_(static_cast<GLuint>(previous_)); }

 private:
  Bind bind_;
  GLint previous_ = 0;
};

}  // namespace sky::gl
