// Render to an image file (app/io/capture.h).
#include "app/io/capture.h"

#include <exception>
#include <optional>
#include <vector>

#include "presets/atomic_file.h"

namespace sky::app {

core::Result WriteRenderedImage(const render::SkyRenderer& renderer, ImageFormat format,
                                const std::string& path) {
  const int width = renderer.info().width;
  const int height = renderer.info().height;
  EncodedImage image;
  if (IsLinear(format)) {
    const std::vector<float> pixels = renderer.ReadLinearRgba();
    image = format == ImageFormat::kHdr ? EncodeHdr(pixels, width, height) : EncodeExr(pixels, width, height);
  } else {
    image = EncodePng(renderer.ReadDisplayRgba8(), width, height);
  }
  if (!image.Ok()) return core::Result::Error(path + ": " + image.error);
  const presets::WriteResult written = presets::WriteFileAtomically(path, image.bytes);
  return written.Ok() ? core::Result::Ok() : core::Result::Error(written.error);
}

core::Result RenderImageFile(render::SkyRenderer& renderer, const core::Scene& scene, int width, int height,
                             render::Projection projection, const std::string& path) {
  const std::optional<ImageFormat> format = ImageFormatFromPath(path);
  if (!format) return core::Result::Error(path + ": unknown image extension (use .png, .hdr or .exr)");
  try {
    renderer.Render(scene, width, height, projection);
  } catch (const std::exception& error) {
    return core::Result::Error(std::string("rendering failed: ") + error.what());
  }
  return WriteRenderedImage(renderer, *format, path);
}

}  // namespace sky::app
