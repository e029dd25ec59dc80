// Texture creation (glTexImage, GL 3.3 has no immutable storage), uploads and sampler state.
#include "renderer/gl/texture.h"

#include "renderer/gl/scoped_binding.h"

#include <stdexcept>
#include <string>

namespace sky::gl {
namespace {

struct FormatInfo {
  GLenum internal_format;
  GLenum pixel_format;
  int components;
  std::string_view name;
};

FormatInfo Info(TextureFormat format) {
  switch (format) {
    case TextureFormat::kR16F:
      return {GL_R16F, GL_RED, 1, "R16F"};
    case TextureFormat::kR32F:
      return {GL_R32F, GL_RED, 1, "R32F"};
    case TextureFormat::kRG16F:
      return {GL_RG16F, GL_RG, 2, "RG16F"};
    case TextureFormat::kRG32F:
      return {GL_RG32F, GL_RG, 2, "RG32F"};
    case TextureFormat::kRGBA16F:
      return {GL_RGBA16F, GL_RGBA, 4, "RGBA16F"};
    case TextureFormat::kRGBA32F:
      return {GL_RGBA32F, GL_RGBA, 4, "RGBA32F"};
    case TextureFormat::kRGBA8:
      return {GL_RGBA8, GL_RGBA, 4, "RGBA8"};
    case TextureFormat::kDepth32F:
      return {GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, 1, "DEPTH32F"};
  }
  throw std::invalid_argument("unknown TextureFormat");
}

GLenum BindingQuery(GLenum target) {
  if (target == GL_TEXTURE_2D_ARRAY) return GL_TEXTURE_BINDING_2D_ARRAY;
  return target == GL_TEXTURE_3D ? GL_TEXTURE_BINDING_3D : GL_TEXTURE_BINDING_2D;
}

auto BindScoped(GLenum target, GLuint id) {
  return ScopedBinding(BindingQuery(target), id, [target](GLuint name) { glBindTexture(target, name); });
}

auto UnbindPixelUnpackBuffer() {
  return ScopedBinding(GL_PIXEL_UNPACK_BUFFER_BINDING, 0,
                       [](GLuint name) { glBindBuffer(GL_PIXEL_UNPACK_BUFFER, name); });
}

// glTexImage for the whole of level 0; texels may be null (undefined contents).
void Specify(GLenum target, TextureFormat format, int width, int height, int depth, const float* texels) {
  const FormatInfo info = Info(format);
  const auto internal_format = static_cast<GLint>(info.internal_format);
  if (target == GL_TEXTURE_3D || target == GL_TEXTURE_2D_ARRAY) {
    glTexImage3D(target, 0, internal_format, width, height, depth, 0, info.pixel_format, GL_FLOAT, texels);
  } else {
    glTexImage2D(target, 0, internal_format, width, height, 0, info.pixel_format, GL_FLOAT, texels);
  }
}

// glTexSubImage over the whole of level 0.
void Replace(GLenum target, TextureFormat format, int width, int height, int depth, const float* texels) {
  const FormatInfo info = Info(format);
  if (target == GL_TEXTURE_3D || target == GL_TEXTURE_2D_ARRAY) {
    glTexSubImage3D(target, 0, 0, 0, 0, width, height, depth, info.pixel_format, GL_FLOAT, texels);
  } else {
    glTexSubImage2D(target, 0, 0, 0, width, height, info.pixel_format, GL_FLOAT, texels);
  }
}

}  // namespace

int ComponentCount(TextureFormat format) { return Info(format).components; }
GLenum InternalFormat(TextureFormat format) { return Info(format).internal_format; }
std::string_view FormatName(TextureFormat format) { return Info(format).name; }

Texture Texture::Create2D(std::string_view label, int width, int height, TextureFormat format) {
  return Create(label, GL_TEXTURE_2D, width, height, 1, format);
}

Texture Texture::Create3D(std::string_view label, int width, int height, int depth, TextureFormat format) {
  return Create(label, GL_TEXTURE_3D, width, height, depth, format);
}

Texture Texture::Create2DArray(std::string_view label, int width, int height, int layers, TextureFormat format) {
  return Create(label, GL_TEXTURE_2D_ARRAY, width, height, layers, format);
}

Texture Texture::Create(std::string_view label, GLenum target, int width, int height, int depth,
                        TextureFormat format) {
  if (width <= 0 || height <= 0 || depth <= 0) {
    throw std::invalid_argument("texture '" + std::string(label) + "': size " + std::to_string(width) + "x" +
                                std::to_string(height) + "x" + std::to_string(depth) + " is not positive");
  }
  GLuint id = 0;
  glGenTextures(1, &id);
  Texture texture;
  texture.handle_ = Handle<DeleteTexture>(id);
  texture.target_ = target;
  texture.format_ = format;
  texture.width_ = width;
  texture.height_ = height;
  texture.depth_ = depth;
  {
    const auto bound = BindScoped(target, id);
    const auto unpack = UnbindPixelUnpackBuffer();
    Specify(target, format, width, height, depth, nullptr);
    glTexParameteri(target, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, 0);
  }
  texture.SetFilter(GL_LINEAR);
  texture.SetWrap(GL_CLAMP_TO_EDGE);
  LabelObject(GL_TEXTURE, id, label);
  return texture;
}

void Texture::Upload(std::span<const float> texels) {
  const auto expected = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) *
                        static_cast<std::size_t>(depth_) * static_cast<std::size_t>(ComponentCount(format_));
  if (texels.size() != expected) {
    throw std::invalid_argument("Texture::Upload: " + std::to_string(texels.size()) + " floats for a " +
                                std::string(FormatName(format_)) + " texture that holds " +
                                std::to_string(expected));
  }
  const auto bound = BindScoped(target_, id());
  const auto unpack = UnbindPixelUnpackBuffer();
  GLint alignment = 4;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  Replace(target_, format_, width_, height_, depth_, texels.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
}

void Texture::SetFilter(GLenum filter) {
  const auto bound = BindScoped(target_, id());
  glTexParameteri(target_, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(filter));
  glTexParameteri(target_, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(filter));
}

void Texture::SetDepthCompare(GLenum func) {
  const auto bound = BindScoped(target_, id());
  glTexParameteri(target_, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(target_, GL_TEXTURE_COMPARE_FUNC, static_cast<GLint>(func));
}

void Texture::SetWrap(GLenum wrap) {
  const auto bound = BindScoped(target_, id());
  glTexParameteri(target_, GL_TEXTURE_WRAP_S, static_cast<GLint>(wrap));
  glTexParameteri(target_, GL_TEXTURE_WRAP_T, static_cast<GLint>(wrap));
  if (target_ == GL_TEXTURE_3D) glTexParameteri(target_, GL_TEXTURE_WRAP_R, static_cast<GLint>(wrap));
}

void Texture::Bind(GLuint unit) const {
  glActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(target_, id());
}

}  // namespace sky::gl
