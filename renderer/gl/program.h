// Program: a linked GL shader program, built from named source chunks (version line, generated defines,
// common code, the pass) passed to glShaderSource as separate strings, so errors name the chunk they are in.
#pragma once

#include "renderer/gl/handle.h"

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sky::gl {

// A shader (or program) that does not compile or link; what() holds the log with chunk names.
class ShaderError : public GlError {
 public:
  using GlError::GlError;
};

// One piece of a shader stage: a .glsl file, or generated text named in angle brackets ("<defines>").
struct ShaderChunk {
  std::string name;
  std::string text;
};

// The stages of a program, each a list of chunks in order; the first chunk of each holds the #version line.
struct ProgramSource {
  std::string label;  // names the program in messages and debuggers
  std::vector<ShaderChunk> vertex;
  std::vector<ShaderChunk> fragment;
};

struct ProgramBuild;
ProgramBuild TryBuildProgram(const ProgramSource& source);

class Program {
 public:
  Program() noexcept = default;

  void Use() const;
  // The location of active uniform `name`, or -1 when the program has none (declared but unused counts as
  // none).
  GLint UniformLocation(std::string_view name) const;
  // Set a uniform of this program, which must be in use (Use()); false when `name` is not active.
  bool SetInt(std::string_view name, GLint value) const;
  bool SetFloat(std::string_view name, GLfloat value) const;
  bool SetVec4(std::string_view name, GLfloat x, GLfloat y, GLfloat z, GLfloat w) const;
  // Points uniform block `block` at binding point `binding` (GL 3.3 has no layout(binding)). When
  // expected_size_bytes is not 0, throws GlError unless the block's std140 size matches it (rounded up to 16
  // bytes). Returns false when the program has no active block of that name.
  bool BindUniformBlock(std::string_view block, GLuint binding, std::size_t expected_size_bytes = 0) const;

  GLuint id() const noexcept { return handle_.id(); }
  explicit operator bool() const noexcept { return static_cast<bool>(handle_); }
  const std::string& label() const noexcept { return label_; }
  // The names of the program's active sampler uniforms, read once after linking. A sampler the caller
  // does not point at a texture reads unit 0: callers check every one (e.g. render::BindSamplers).
  const std::vector<std::string>& samplers() const noexcept { return samplers_; }

 private:
  friend ProgramBuild TryBuildProgram(const ProgramSource& source);

  Handle<DeleteProgram> handle_;
  std::string label_;
  std::vector<std::string> samplers_;
};

// The outcome of building a program: the program, or the log saying why not.
struct ProgramBuild {
  Program program;  // empty when the build failed
  std::string log;  // compile and link messages with chunk names; may hold warnings when it succeeded
  bool ok() const noexcept { return static_cast<bool>(program); }
};

// Compiles and links `source`; a failure is returned, not thrown (shader reloads).
ProgramBuild TryBuildProgram(const ProgramSource& source);
// Compiles and links `source`; throws ShaderError with the log on failure (built-in shaders at start-up).
Program BuildProgram(const ProgramSource& source);

// Rewrites the source locations in a compile log ("0:12(5): error" as Mesa writes it, "0(12) : error" as
// NVIDIA does, "ERROR: 0:12:" elsewhere) to "chunk-name:line". A leading number above 0 is read as the
// string index of glShaderSource; 0 with a line past the first chunk as a line of the strings concatenated
// (Mesa's way), counting each chunk as ending with a newline.
std::string MapShaderLog(std::string_view log, std::span<const ShaderChunk> chunks);

}  // namespace sky::gl
