// VertexArray: a GL vertex array object. Core profile draws need one bound even when the vertex shader
// makes its own vertices, as the full-screen triangle does.
#pragma once

#include "renderer/gl/handle.h"

#include <string_view>

namespace sky::gl {

class VertexArray {
 public:
  VertexArray() noexcept = default;
  static VertexArray Create(std::string_view label);

  void Bind() const;

  GLuint id() const noexcept { return handle_.id(); }
  explicit operator bool() const noexcept { return static_cast<bool>(handle_); }

 private:
  Handle<DeleteVertexArray> handle_;
};

// Draws the full-screen triangle of fullscreen.vert.glsl (three vertices from gl_VertexID) with `empty`,
// a vertex array without attributes, bound. The caller has bound the program and the target.
void DrawFullscreenTriangle(const VertexArray& empty);

}  // namespace sky::gl
