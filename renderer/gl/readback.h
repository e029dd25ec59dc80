// Readback of float images to the CPU for tests, golden images and benchmarks (the GPU waits to finish).
#pragma once

#include "renderer/gl/framebuffer.h"
#include "renderer/gl/texture.h"

#include <vector>

namespace sky::gl {

// RGBA floats of a rectangle of colour attachment `attachment` of `framebuffer`, rows bottom up, unclamped
// (an RGBA32F attachment reads back exactly).
std::vector<float> ReadPixelsRgba(const Framebuffer& framebuffer, int attachment, int x, int y, int width,
                                  int height);
// RGBA floats of all of level 0 of `texture` (missing channels read as G=B=0, A=1), x fastest, rows bottom
// up, then slices.
std::vector<float> ReadTextureRgba(const Texture& texture);

}  // namespace sky::gl
