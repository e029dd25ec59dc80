// VertexArray creation and the attribute-less full-screen triangle draw.
#include "renderer/gl/vertex_array.h"

#include "renderer/gl/scoped_binding.h"

namespace sky::gl {

VertexArray VertexArray::Create(std::string_view label) {
  GLuint id = 0;
  glGenVertexArrays(1, &id);
  VertexArray vertex_array;
  vertex_array.handle_ = Handle<DeleteVertexArray>(id);
  {
    const ScopedBinding bound(GL_VERTEX_ARRAY_BINDING, id, [](GLuint name) { glBindVertexArray(name); });
  }
  LabelObject(GL_VERTEX_ARRAY, id, label);
  return vertex_array;
}

void VertexArray::Bind() const { glBindVertexArray(id()); }

void DrawFullscreenTriangle(const VertexArray& empty) {
  empty.Bind();
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace sky::gl
