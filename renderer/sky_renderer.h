// SkyRenderer: draws a scene's sky by raymarched single scattering into an RGBA32F HDR target (linear
// radiance), then tone-maps it into an RGBA8 display target. Needs a current GL 3.3 core context.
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

namespace sky::render {

// The method and samples a render used, for reports.
struct RenderInfo {
  int width = 0;
  int height = 0;
  Projection projection = Projection::kPerspective;
  int view_samples = 0;
  int light_samples = 0;  // 0: light march off (sun path treated as unattenuated)
};

const char* ProjectionName(Projection projection);

class SkyRenderer {
 public:
  // Builds nothing yet: programs are compiled on first use, targets sized on the first Render.
  SkyRenderer();

  // Sky pass ("sky") then tone-map pass ("tonemap"), each timed. The targets are re-created only
  // when the size changes. Terrain is not drawn yet; render.method "lut" draws the raymarch.
  // Throws std::invalid_argument for a non-positive size.
  void Render(const core::Scene& scene, int width, int height, Projection projection);

  // Linear radiance RGBA (alpha 1), width * height * 4 floats, row 0 at the top. Finite everywhere.
  std::vector<float> ReadLinearRgba() const;
  // Exposed, tone-mapped, sRGB-encoded, dithered RGBA8, row 0 at the top.
  std::vector<std::uint8_t> ReadDisplayRgba8() const;

  const RenderInfo& info() const noexcept { return info_; }
  const gl::GpuTimer& timer() const noexcept { return timer_; }
  gl::GpuTimer& timer() noexcept { return timer_; }

 private:
  void EnsureTargets(int width, int height);

  gl::ProgramCache programs_;
  gl::VertexArray empty_;
  gl::UniformBuffer<SkyParams> params_;
  gl::Texture hdr_;
  gl::Framebuffer hdr_target_;
  gl::Texture display_;
  gl::Framebuffer display_target_;
  gl::GpuTimer timer_;
  RenderInfo info_;
};

}  // namespace sky::render
