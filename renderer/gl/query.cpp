// Query creation, begin/end and result reads.
#include "renderer/gl/query.h"

namespace sky::gl {

Query Query::Create(std::string_view label, GLenum target) {
  Query query;
  query.target_ = target;
  GLuint id = 0;
  if (epoxy_gl_version() >= 45 || epoxy_has_gl_extension("GL_ARB_direct_state_access")) {
    glCreateQueries(target, 1, &id);
    query.handle_ = Handle<DeleteQuery>(id);
    LabelObject(GL_QUERY, id, label);
  } else {
    glGenQueries(1, &id);
    query.handle_ = Handle<DeleteQuery>(id);
  }
  return query;
}

void Query::Begin() const { glBeginQuery(target_, id()); }

void Query::End() const { glEndQuery(target_); }

bool Query::ResultAvailable() const {
  GLuint available = GL_FALSE;
  glGetQueryObjectuiv(id(), GL_QUERY_RESULT_AVAILABLE, &available);
  return available == GL_TRUE;
}

std::uint64_t Query::Result() const {
  GLuint64 result = 0;
  glGetQueryObjectui64v(id(), GL_QUERY_RESULT, &result);
  return result;
}

}  // namespace sky::gl
