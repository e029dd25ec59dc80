// Query: a GL query object of one target (GL_TIME_ELAPSED, GL_SAMPLES_PASSED, ...).
#pragma once

#include "renderer/gl/handle.h"

#include <cstdint>
#include <string_view>

namespace sky::gl {

class Query {
 public:
  Query() noexcept = default;
  // A GL 3.3 query object exists only after its first Begin, so it can be labelled at creation only where
  // GL 4.5 / ARB_direct_state_access lets it be created up front; elsewhere it stays unlabelled.
  static Query Create(std::string_view label, GLenum target);

  void Begin() const;
  void End() const;
  // True once the result of the last Begin/End can be read without waiting (GL_QUERY_RESULT_AVAILABLE).
  bool ResultAvailable() const;
  // The result of the last Begin/End (nanoseconds for GL_TIME_ELAPSED); waits for the GPU if need be.
  std::uint64_t Result() const;

  GLuint id() const noexcept { return handle_.id(); }
  explicit operator bool() const noexcept { return static_cast<bool>(handle_); }
  GLenum target() const noexcept { return target_; }

 private:
  Handle<DeleteQuery> handle_;
  GLenum target_ = GL_TIME_ELAPSED;
};

}  // namespace sky::gl
