// Readback of images to the CPU for tests, golden images and benchmarks (the GPU waits to finish), and
// the row flip from GL's bottom-up order.
#pragma once

#include "renderer/gl/framebuffer.h"
#include "renderer/gl/texture.h"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace sky::gl {

// Reverses the row order of an image of `height` rows of `row_length` elements: GL reads rows bottom
// up, images are stored top down.
template <typename T>
void FlipRows(std::vector<T>& pixels, std::size_t row_length, int height) {
  for (int top = 0, bottom = height - 1; top < bottom; ++top, --bottom) {
    std::swap_ranges(pixels.begin() + static_cast<std::ptrdiff_t>(top * row_length),
                     pixels.begin() + static_cast<std::ptrdiff_t>((top + 1) * row_length),
                     pixels.begin() + static_cast<std::ptrdiff_t>(bottom * row_length));
  }
}

// RGBA floats of a rectangle of colour attachment `attachment` of `framebuffer`, rows bottom up, unclamped
// (an RGBA32F attachment reads back exactly).
std::vector<float> ReadPixelsRgba(const Framebuffer& framebuffer, int attachment, int x, int y, int width,
                                  int height);
// RGBA floats of all of level 0 of `texture` (missing channels read as G=B=0, A=1), x fastest, rows bottom
// up, then slices.
std::vector<float> ReadTextureRgba(const Texture& texture);

}  // namespace sky::gl
