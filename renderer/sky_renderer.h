// SkyRenderer: draws a scene's terrain (lit, with aerial perspective) and its sky by raymarched single
// scattering (with the shaded planet ground) into an RGBA32F HDR target (linear radiance), then tone-maps
// it into an RGBA8 display target. Needs a current GL 3.3 core context.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "renderer/core/scene.h"
#include "renderer/gl/framebuffer.h"
#include "renderer/gl/gpu_timer.h"
#include "renderer/gl/program_cache.h"
#include "renderer/gl/texture.h"
#include "renderer/gl/uniform_buffer.h"
#include "renderer/gl/vertex_array.h"
#include "renderer/sky_params.h"
#include "renderer/terrain_mesh_buffers.h"

namespace sky::render {

// The method and samples a render used, for reports.
struct RenderInfo {
  int width = 0;
  int height = 0;
  Projection projection = Projection::kPerspective;
  int view_samples = 0;
  int light_samples = 0;  // 0: light march off (sun path treated as unattenuated)
  bool terrain = false;   // the terrain pass ran (terrain.enabled and a perspective projection)
};

const char* ProjectionName(Projection projection);

class SkyRenderer {
 public:
  // Builds nothing yet: programs are compiled on first use, targets sized on the first Render.
  SkyRenderer();

  // Terrain pass ("terrain", when terrain.enabled and the projection is perspective), sky pass ("sky")
  // on the pixels the terrain left uncovered (stencil), then tone-map pass ("tonemap"), each timed. The
  // targets are re-created only when the size changes, the terrain mesh only when the terrain or the
  // planet radius change. render.method "lut" draws the raymarch. Equirect images draw no terrain (its
  // triangles would need splitting at the seam and poles), only the planet's ground.
  // Throws std::invalid_argument for a non-positive size.
  void Render(const core::Scene& scene, int width, int height, Projection projection);

  // Linear radiance RGBA (alpha 1), width * height * 4 floats, row 0 at the top. Finite everywhere.
  std::vector<float> ReadLinearRgba() const;
  // Distance (km) from the camera to the terrain along each pixel's ray, row 0 at the top; +infinity
  // where no terrain covers the pixel (or the terrain pass did not run).
  std::vector<float> ReadTerrainDistanceKm() const;
  // Exposed, tone-mapped, sRGB-encoded, dithered RGBA8, row 0 at the top.
  std::vector<std::uint8_t> ReadDisplayRgba8() const;

  // Draws the display image over the default framebuffer's rectangle (0, 0, width, height), scaled
  // with linear filtering (the editor's viewport; the image may be rendered at a lower resolution).
  void BlitDisplayToDefault(int width, int height) const;

  const RenderInfo& info() const noexcept { return info_; }
  const gl::GpuTimer& timer() const noexcept { return timer_; }
  const TerrainMeshBuffers& terrain_mesh() const noexcept { return terrain_mesh_; }
  gl::GpuTimer& timer() noexcept { return timer_; }

 private:
  void EnsureTargets(int width, int height);

  gl::ProgramCache programs_;
  gl::VertexArray empty_;
  gl::UniformBuffer<SkyParams> params_;
  gl::Texture hdr_;
  gl::Renderbuffer depth_stencil_;  // terrain depth test; stencil 1 where terrain covers the pixel
  gl::Framebuffer hdr_target_;
  TerrainMeshBuffers terrain_mesh_;
  gl::Texture display_;
  gl::Framebuffer display_target_;
  gl::GpuTimer timer_;
  RenderInfo info_;
};

}  // namespace sky::render
