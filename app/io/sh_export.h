// The environment's spherical-harmonic irradiance as `skyeditor export-sh` and the editor's export write it:
// render the equirect map (linear, no sun disk), project it (app/io/spherical_harmonics.h), format the JSON.
#pragma once

#include <string>

#include "app/io/spherical_harmonics.h"
#include "renderer/sky_renderer.h"

namespace sky::app {

// Renders `scene`'s environment map at width x width/2 without the sun disk and projects it: radiance SH.
ShRgb RenderShRadiance(render::SkyRenderer& renderer, core::Scene scene, int width);

// The JSON document (docs/cli.md): conventions, then "irradiance" and "radiance", 9 RGB rows each.
std::string ShIrradianceJson(const std::string& preset, const ShRgb& radiance, int width, int height);

}  // namespace sky::app
