// Rendering a scene into an image file, shared by `skyeditor render` and the editor's screenshot and
// environment-map export: PNG from the display image, HDR/EXR from the linear radiance, written
// atomically so a failure leaves no partial file.
#pragma once

#include <string>

#include "app/io/image_io.h"
#include "renderer/core/result.h"
#include "renderer/sky_renderer.h"

namespace sky::app {

// Encodes what `renderer` rendered last in `format` (linear radiance for HDR/EXR, the display image
// for PNG) and writes it to `path` atomically. The error names the path.
core::Result WriteRenderedImage(const render::SkyRenderer& renderer, ImageFormat format,
                                const std::string& path);

// Renders `scene` at width x height in `projection` with `renderer` and writes it to `path`, the
// format from the extension. The error names the path (or says why rendering failed).
core::Result RenderImageFile(render::SkyRenderer& renderer, const core::Scene& scene, int width, int height,
                             render::Projection projection, const std::string& path);

}  // namespace sky::app
