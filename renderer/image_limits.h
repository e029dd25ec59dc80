// The largest image the renderer makes, checked before any GL work by every command and by the
// editor (docs/cli.md, "Limits"). Pure: no GL, so the command line checks it while parsing.
#pragma once

#include <cstdint>
#include <string>

namespace sky::render {

// The most pixels along one side (what --width, --height, --size and a script's export accept).
inline constexpr int kMaxImageDimension = 16384;
// The most pixels of one image: 2^26 (8192 x 8192, 16384 x 4096), 1 GiB in the renderer's 16-byte
// RGBA32F target. Measured on Mesa 22.3's llvmpipe, which refuses a texture of 1.5 GiB or more with its
// tile padding (16384 x 6000 renders, 16384 x 6144 gives GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT); the
// margin covers the padding of any shape, and GL_MAX_TEXTURE_SIZE is checked as well (CheckRenderSize).
inline constexpr std::int64_t kMaxImagePixels = std::int64_t{1} << 26;

// Empty when width x height may be rendered; otherwise why not, naming the size and the limit.
inline std::string CheckImageSize(int width, int height) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width < 1 || height < 1 || width > kMaxImageDimension || height > kMaxImageDimension) {
    return "image size " + size + ": each side must be from 1 to " + std::to_string(kMaxImageDimension) +
           " pixels";
  }
  const std::int64_t pixels = std::int64_t{width} * height;
  if (pixels > kMaxImagePixels) {
    return "image size " + size + " is " + std::to_string(pixels) + " pixels, more than the " +
           std::to_string(kMaxImagePixels) + " an image may have (8192x8192)";
  }
  return {};
}

}  // namespace sky::render
