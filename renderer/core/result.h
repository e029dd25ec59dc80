// What a fallible action returns (a document or file action, a paste, an export): success, or an error
// message that names the field (JSON pointer) or the path it concerns. Header-only; in core because the io
// layer and the editor both return it and core is the layer below both.
#pragma once

#include <string>
#include <utility>

namespace sky::core {

class Result {
 public:
  Result() = default;  // success
  static Result Ok() { return Result(); }
  // A failure; an empty message reads as "failed" so that a failure is never mistaken for success.
  static Result Error(std::string message) {
    Result result;
    result.error_ = message.empty() ? std::string("failed") : std::move(message);
    return result;
  }
  bool ok() const { return error_.empty(); }
  explicit operator bool() const { return ok(); }
  const std::string& error() const { return error_; }  // empty on success

 private:
  std::string error_;
};

}  // namespace sky::core
