// Rendering a scene's cube map (app/io/cube_map.h: OpenGL's face order and orientation) into image files:
// one horizontal cross or six face files, PNG from the display image, HDR/EXR from linear radiance,
// each written atomically. Shared by `skyeditor render --projection cube` and the editor's export.
#pragma once

#include <string>
#include <vector>

#include "app/io/image_io.h"
#include "renderer/core/result.h"
#include "renderer/sky_renderer.h"

namespace sky::app {

enum class CubeLayout { kCross, kFaces };

// The face files of `path` for the faces layout: "sky.exr" -> sky_px.exr, sky_nx.exr, ... (OpenGL order).
std::vector<std::string> CubeFacePaths(const std::string& path);

// Renders the six faces of `scene` (size x size each, seen from the scene's camera position, 90 degree
// views; terrain is not drawn, as in equirect images) and writes them to `path` (the cross) or to
// CubeFacePaths(path). Appends each file written to `written`. Returns an error naming the path; a failed
// write leaves the files already written (each one whole).
core::Result RenderCubeMapFiles(render::SkyRenderer& renderer, const core::Scene& scene, int size,
                               CubeLayout layout, const std::string& path, std::vector<std::string>* written);

}  // namespace sky::app
