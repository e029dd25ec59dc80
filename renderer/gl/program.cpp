// Program building: compile each stage from its chunks, link, and map log locations back to chunk names.
#include "renderer/gl/program.h"

#include <algorithm>
#include <regex>

namespace sky::gl {
namespace {

std::size_t LineCount(std::string_view text) {
  const auto newlines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
  return newlines + ((!text.empty() && text.back() != '\n') ? 1 : 0);
}

using ShaderHandle = Handle<DeleteShader>;

std::string ShaderLog(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 0)), '\0');
  if (length > 0) glGetShaderInfoLog(shader, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

std::string ProgramLog(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 0)), '\0');
  if (length > 0) glGetProgramInfoLog(program, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

// Compiles one stage; on failure `shader` stays empty. Appends the mapped log, if any, to `log`.
ShaderHandle CompileStage(GLenum stage, std::string_view stage_name, const ProgramSource& source,
                          std::span<const ShaderChunk> chunks, std::string& log) {
  const std::string shader_name = std::string(stage_name) + " shader of '" + source.label + "'";
  if (chunks.empty()) {
    log += shader_name + " has no source chunks\n";
    return {};
  }
  std::vector<std::string> texts;
  texts.reserve(chunks.size());
  for (const ShaderChunk& chunk : chunks) {
    texts.push_back(chunk.text);
    if (!chunk.text.empty() && chunk.text.back() != '\n') texts.back() += '\n';
  }
  std::vector<const GLchar*> strings;
  std::vector<GLint> lengths;
  for (const std::string& text : texts) {
    strings.push_back(text.data());
    lengths.push_back(static_cast<GLint>(text.size()));
  }
  ShaderHandle shader(glCreateShader(stage));
  glShaderSource(shader.id(), static_cast<GLsizei>(strings.size()), strings.data(), lengths.data());
  glCompileShader(shader.id());
  GLint compiled = GL_FALSE;
  glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &compiled);
  const std::string stage_log = ShaderLog(shader.id());
  if (compiled != GL_TRUE) {
    log += shader_name + " does not compile:\n";
  } else if (!stage_log.empty()) {
    log += shader_name + " compiled with messages:\n";
  }
  if (!stage_log.empty()) log += MapShaderLog(stage_log, chunks) + "\n";
  if (compiled != GL_TRUE) return {};
  return shader;
}

}  // namespace

void Program::Use() const { glUseProgram(id()); }

GLint Program::UniformLocation(std::string_view name) const {
  return glGetUniformLocation(id(), std::string(name).c_str());
}

bool Program::SetInt(std::string_view name, GLint value) const {
  const GLint location = UniformLocation(name);
  if (location >= 0) glUniform1i(location, value);
  return location >= 0;
}

bool Program::SetFloat(std::string_view name, GLfloat value) const {
  const GLint location = UniformLocation(name);
  if (location >= 0) glUniform1f(location, value);
  return location >= 0;
}

bool Program::SetVec4(std::string_view name, GLfloat x, GLfloat y, GLfloat z, GLfloat w) const {
  const GLint location = UniformLocation(name);
  if (location >= 0) glUniform4f(location, x, y, z, w);
  return location >= 0;
}

bool Program::BindUniformBlock(std::string_view block, GLuint binding,
                               std::size_t expected_size_bytes) const {
  const std::string block_name(block);
  const GLuint index = glGetUniformBlockIndex(id(), block_name.c_str());
  if (index == GL_INVALID_INDEX) return false;
  if (expected_size_bytes != 0) {
    GLint size = 0;
    glGetActiveUniformBlockiv(id(), index, GL_UNIFORM_BLOCK_DATA_SIZE, &size);
    const auto glsl_size = static_cast<std::size_t>(size);
    constexpr std::size_t kVec4Bytes = 16;
    const std::size_t padded = (glsl_size + kVec4Bytes - 1) / kVec4Bytes * kVec4Bytes;
    if (glsl_size != expected_size_bytes && padded != expected_size_bytes) {
      throw GlError("uniform block '" + block_name + "' of program '" + label_ + "' is " +
                    std::to_string(glsl_size) + " bytes in GLSL (std140) but " +
                    std::to_string(expected_size_bytes) + " bytes in C++");
    }
  }
  glUniformBlockBinding(id(), index, binding);
  return true;
}

namespace {

bool IsSamplerType(GLenum type) {
  switch (type) {
    case GL_SAMPLER_1D:
    case GL_SAMPLER_2D:
    case GL_SAMPLER_3D:
    case GL_SAMPLER_CUBE:
    case GL_SAMPLER_2D_SHADOW:
    case GL_SAMPLER_2D_ARRAY:
    case GL_SAMPLER_2D_ARRAY_SHADOW:
    case GL_SAMPLER_2D_RECT:
    case GL_SAMPLER_BUFFER:
    case GL_SAMPLER_2D_MULTISAMPLE:
    case GL_INT_SAMPLER_2D:
    case GL_INT_SAMPLER_3D:
    case GL_UNSIGNED_INT_SAMPLER_2D:
    case GL_UNSIGNED_INT_SAMPLER_3D:
      return true;
    default:
      return false;
  }
}

// The names of `program`'s active uniforms of a sampler type (arrays by their base name).
std::vector<std::string> ActiveSamplers(GLuint program) {
  GLint count = 0;
  GLint longest = 0;
  glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &count);
  glGetProgramiv(program, GL_ACTIVE_UNIFORM_MAX_LENGTH, &longest);
  std::vector<std::string> samplers;
  std::string name(static_cast<std::size_t>(std::max(longest, 1)), '\0');
  for (GLint i = 0; i < count; ++i) {
    GLsizei length = 0;
    GLint size = 0;
    GLenum type = 0;
    glGetActiveUniform(program, static_cast<GLuint>(i), longest, &length, &size, &type, name.data());
    if (!IsSamplerType(type)) continue;
    std::string sampler = name.substr(0, static_cast<std::size_t>(length));
    if (const std::size_t bracket = sampler.find('['); bracket != std::string::npos) sampler.resize(bracket);
    samplers.push_back(sampler);
  }
  return samplers;
}

}  // namespace

ProgramBuild TryBuildProgram(const ProgramSource& source) {
  ProgramBuild build;
  const ShaderHandle vertex = CompileStage(GL_VERTEX_SHADER, "vertex", source, source.vertex, build.log);
  const ShaderHandle fragment =
      CompileStage(GL_FRAGMENT_SHADER, "fragment", source, source.fragment, build.log);
  if (!vertex || !fragment) return build;

  Program program;
  program.handle_ = Handle<DeleteProgram>(glCreateProgram());
  program.label_ = source.label;
  glAttachShader(program.id(), vertex.id());
  glAttachShader(program.id(), fragment.id());
  glLinkProgram(program.id());
  GLint linked = GL_FALSE;
  glGetProgramiv(program.id(), GL_LINK_STATUS, &linked);
  glDetachShader(program.id(), vertex.id());
  glDetachShader(program.id(), fragment.id());
  const std::string link_log = ProgramLog(program.id());
  if (linked != GL_TRUE) {
    build.log += "program '" + source.label + "' does not link:\n" + link_log + "\n";
    return build;
  }
  if (!link_log.empty())
    build.log += "program '" + source.label + "' linked with messages:\n" + link_log + "\n";
  LabelObject(GL_PROGRAM, program.id(), source.label);
  program.samplers_ = ActiveSamplers(program.id());
  build.program = std::move(program);
  return build;
}

Program BuildProgram(const ProgramSource& source) {
  ProgramBuild build = TryBuildProgram(source);
  if (!build.ok()) throw ShaderError(build.log);
  return std::move(build.program);
}

std::string MapShaderLog(std::string_view log, std::span<const ShaderChunk> chunks) {
  // prefix, string index, separator, line, rest: "0:12(5): error", "0(12) : error", "ERROR: 0:12: ...".
  static const std::regex kLocation(R"(^(\s*(?:ERROR|WARNING|error|warning)?:?\s*)(\d+)([:(])(\d+)(.*)$)");
  std::vector<std::size_t> first_line;  // 1-based line of each chunk's first line in the concatenation
  std::size_t next_line = 1;
  for (const ShaderChunk& chunk : chunks) {
    first_line.push_back(next_line);
    next_line += LineCount(chunk.text);
  }

  std::string mapped;
  std::size_t begin = 0;
  while (begin <= log.size()) {
    const std::size_t end = std::min(log.find('\n', begin), log.size());
    const std::string line(log.substr(begin, end - begin));
    std::smatch match;
    std::string out = line;
    if (std::regex_match(line, match, kLocation)) {
      const std::size_t index = std::stoul(match[2].str());
      const std::size_t number = std::stoul(match[4].str());
      std::size_t chunk = chunks.size();
      std::size_t local = number;
      if (index > 0 && index < chunks.size()) {
        chunk = index;
      } else if (index == 0) {
        for (std::size_t i = chunks.size(); i-- > 0;) {
          if (number >= first_line[i] && number < first_line[i] + LineCount(chunks[i].text)) {
            chunk = i;
            local = number - first_line[i] + 1;
            break;
          }
        }
      }
      if (chunk < chunks.size()) {
        out = match[1].str() + chunks[chunk].name + match[3].str() + std::to_string(local) + match[5].str();
      }
    }
    mapped += out;
    if (end == log.size()) break;
    mapped += '\n';
    begin = end + 1;
  }
  return mapped;
}

}  // namespace sky::gl
