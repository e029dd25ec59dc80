// Texture: a 2D or 3D GL texture with one mip level in a float-friendly format (LUTs, render targets).
// Created with linear filtering and clamp-to-edge wrapping, the usual choice for LUTs.
#pragma once

#include "renderer/gl/handle.h"

#include <span>
#include <string_view>

namespace sky::gl {

enum class TextureFormat { kR16F, kR32F, kRG16F, kRG32F, kRGBA16F, kRGBA32F, kRGBA8, kDepth32F };

// Channels per texel: 1, 2 or 4.
int ComponentCount(TextureFormat format);
// The GL internal format (GL_RGBA32F, ...).
GLenum InternalFormat(TextureFormat format);
// "RGBA32F", ... for messages.
std::string_view FormatName(TextureFormat format);

class Texture {
 public:
  Texture() noexcept = default;
  // Throws std::invalid_argument for a size that is not positive.
  static Texture Create2D(std::string_view label, int width, int height, TextureFormat format);
  static Texture Create3D(std::string_view label, int width, int height, int depth, TextureFormat format);
  // A 2D array texture of `layers` layers (GL_TEXTURE_2D_ARRAY); depth() is the layer count.
  static Texture Create2DArray(std::string_view label, int width, int height, int layers, TextureFormat format);

  // Replaces all of level 0: width * height * depth * ComponentCount(format) floats, x fastest, rows bottom
  // up, then slices. Throws std::invalid_argument when the count differs.
  void Upload(std::span<const float> texels);
  // Min and mag filter together: GL_LINEAR or GL_NEAREST.
  void SetFilter(GLenum filter);
  // Every axis: GL_CLAMP_TO_EDGE, GL_REPEAT, ...
  void SetWrap(GLenum wrap);
  // A depth texture read through a shadow sampler: GL_TEXTURE_COMPARE_MODE GL_COMPARE_REF_TO_TEXTURE with
  // `func` (GL_LEQUAL: 1 where the reference is at or before the stored depth).
  void SetDepthCompare(GLenum func);
  // Binds to texture unit `unit` (which becomes the active unit), for a sampler set to that unit.
  void Bind(GLuint unit) const;

  GLuint id() const noexcept { return handle_.id(); }
  explicit operator bool() const noexcept { return static_cast<bool>(handle_); }
  GLenum target() const noexcept { return target_; }  // GL_TEXTURE_2D, GL_TEXTURE_3D or GL_TEXTURE_2D_ARRAY
  TextureFormat format() const noexcept { return format_; }
  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  int depth() const noexcept { return depth_; }  // 1 for 2D

 private:
  static Texture Create(std::string_view label, GLenum target, int width, int height, int depth,
                        TextureFormat format);

  Handle<DeleteTexture> handle_;
  GLenum target_ = GL_TEXTURE_2D;
  TextureFormat format_ = TextureFormat::kRGBA32F;
  int width_ = 0;
  int height_ = 0;
  int depth_ = 0;
};

}  // namespace sky::gl
