// SkyRenderer: shader variants from the scene, the uniform block, the two passes and readback.
#include "renderer/sky_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "renderer/gl/readback.h"

namespace sky::render {
namespace {

constexpr GLuint kSkyParamsBinding = 0;

gl::ProgramKey SkyProgramKey(const core::Scene& scene) {
  gl::ProgramKey key{{"fullscreen.vert.glsl"}, {"atmosphere_common.glsl", "sky_raymarch.frag.glsl"}, {}};
  if (scene.atmosphere.mie.phase == core::MiePhase::kHenyeyGreenstein) key.defines["MIE_PHASE_HG"] = "";
  if (scene.render.light_samples > 0) key.defines["LIGHT_MARCH"] = "";
  return key;
}

gl::ProgramKey TerrainProgramKey(const core::Scene& scene) {
  gl::ProgramKey key{{"atmosphere_common.glsl", "terrain.vert.glsl"},
                     {"atmosphere_common.glsl", "terrain.frag.glsl"},
                     {{"TERRAIN", ""}}};
  if (scene.atmosphere.mie.phase == core::MiePhase::kHenyeyGreenstein) key.defines["MIE_PHASE_HG"] = "";
  if (scene.render.light_samples > 0) key.defines["LIGHT_MARCH"] = "";
  return key;
}

gl::ProgramKey TonemapProgramKey(core::Tonemap tonemap) {
  gl::ProgramKey key{{"fullscreen.vert.glsl"}, {"tonemap.frag.glsl"}, {}};
  switch (tonemap) {
    case core::Tonemap::kAces:
      key.defines["TONEMAP_ACES"] = "";
      break;
    case core::Tonemap::kReinhard:
      key.defines["TONEMAP_REINHARD"] = "";
      break;
    case core::Tonemap::kNone:
      break;
  }
  return key;
}

// Reverses the row order of an image of `row_bytes`-long rows (GL reads bottom up).
template <typename T>
void FlipRows(std::vector<T>& pixels, std::size_t row_length, int height) {
  for (int top = 0, bottom = height - 1; top < bottom; ++top, --bottom) {
    std::swap_ranges(pixels.begin() + static_cast<std::ptrdiff_t>(top * row_length),
                     pixels.begin() + static_cast<std::ptrdiff_t>((top + 1) * row_length),
                     pixels.begin() + static_cast<std::ptrdiff_t>(bottom * row_length));
  }
}

}  // namespace

const char* ProjectionName(Projection projection) {
  return projection == Projection::kEquirect ? "equirect" : "perspective";
}

SkyRenderer::SkyRenderer()
    : empty_(gl::VertexArray::Create("sky fullscreen")),
      params_(gl::UniformBuffer<SkyParams>::Create("SkyParams")) {}

void SkyRenderer::EnsureTargets(int width, int height) {
  if (hdr_ && hdr_.width() == width && hdr_.height() == height) return;
  hdr_ = gl::Texture::Create2D("sky hdr", width, height, gl::TextureFormat::kRGBA32F);
  hdr_.SetFilter(GL_NEAREST);
  depth_stencil_ = gl::Renderbuffer::Create("sky depth stencil", GL_DEPTH24_STENCIL8, width, height);
  hdr_target_ = gl::Framebuffer::Create("sky hdr target");
  hdr_target_.AttachColor(0, hdr_);
  hdr_target_.AttachRenderbuffer(GL_DEPTH_STENCIL_ATTACHMENT, depth_stencil_);
  hdr_target_.CheckComplete();
  display_ = gl::Texture::Create2D("sky display", width, height, gl::TextureFormat::kRGBA8);
  display_target_ = gl::Framebuffer::Create("sky display target");
  display_target_.AttachColor(0, display_);
  display_target_.CheckComplete();
}

void SkyRenderer::Render(const core::Scene& scene, int width, int height, Projection projection) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("SkyRenderer::Render: size must be positive");
  EnsureTargets(width, height);
  const SkyParams params = MakeSkyParams(scene, width, height, projection);
  params_.Update(params);
  const bool terrain = scene.terrain.enabled && projection == Projection::kPerspective;
  info_ = {width, height, projection, params.samples.x, params.samples.y, terrain};

  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_CULL_FACE);
  glViewport(0, 0, width, height);
  // Programs and the mesh first: compiling a variant and building the mesh are CPU work that the GPU
  // timers should not straddle.
  const gl::Program& sky = programs_.Get(SkyProgramKey(scene));
  const gl::Program& tonemap = programs_.Get(TonemapProgramKey(scene.render.tonemap));
  const gl::Program* terrain_program = nullptr;
  if (terrain) {
    terrain_program = &programs_.Get(TerrainProgramKey(scene));
    terrain_mesh_.Update(scene.terrain, scene.atmosphere.planet.radius_km);
  }
  // Clearing before the first timer starts also gives Mesa's llvmpipe a scene to date the query
  // from: its first GL_TIME_ELAPSED query of a context otherwise counts from time 0 (boot).
  hdr_target_.Bind();
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  if (terrain) {
    glDepthMask(GL_TRUE);
    glStencilMask(0xFF);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    const auto scope = timer_.Measure("terrain");
    // Nearest surface wins (depth test on the fragment's log distance); every covered pixel gets stencil 1.
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    terrain_program->Use();
    gl::BindUniformBlock(*terrain_program, "SkyParams", kSkyParamsBinding, params_);
    terrain_mesh_.Draw();
    glDisable(GL_DEPTH_TEST);
    // The sky pass then draws only where stencil is still 0: it never overwrites terrain.
    glStencilFunc(GL_EQUAL, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  } else {
    glClear(GL_COLOR_BUFFER_BIT);
  }
  {
    const auto scope = timer_.Measure("sky");
    sky.Use();
    gl::BindUniformBlock(sky, "SkyParams", kSkyParamsBinding, params_);
    gl::DrawFullscreenTriangle(empty_);
  }
  glDisable(GL_STENCIL_TEST);
  {
    const auto scope = timer_.Measure("tonemap");
    display_target_.Bind();
    tonemap.Use();
    hdr_.Bind(0);
    tonemap.SetInt("hdr_image", 0);
    tonemap.SetFloat("exposure_scale", static_cast<float>(std::exp2(scene.camera.exposure_ev)));
    gl::DrawFullscreenTriangle(empty_);
  }
  gl::Framebuffer::BindDefault();
  timer_.Poll();
  gl::CheckErrors("SkyRenderer::Render");
}

std::vector<float> SkyRenderer::ReadTerrainDistanceKm() const {
  if (!hdr_) return {};
  const int width = hdr_.width();
  const int height = hdr_.height();
  std::vector<float> distance(static_cast<std::size_t>(width) * static_cast<std::size_t>(height),
                              std::numeric_limits<float>::infinity());
  if (!info_.terrain) return distance;
  GLint alignment = 4;
  glGetIntegerv(GL_PACK_ALIGNMENT, &alignment);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  hdr_target_.Bind();
  std::vector<float> depth(distance.size());
  glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  gl::Framebuffer::BindDefault();
  glPixelStorei(GL_PACK_ALIGNMENT, alignment);
  gl::CheckErrors("SkyRenderer::ReadTerrainDistanceKm");
  const double log_range = std::log2(kFarDepthKm / kNearDepthKm);
  for (std::size_t i = 0; i < depth.size(); ++i) {
    if (depth[i] < 1.0f) distance[i] = static_cast<float>(kNearDepthKm * std::exp2(depth[i] * log_range));
  }
  FlipRows(distance, static_cast<std::size_t>(width), height);
  return distance;
}

void SkyRenderer::BlitDisplayToDefault(int width, int height) const {
  if (!display_) return;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, display_target_.id());
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, display_.width(), display_.height(), 0, 0, width, height, GL_COLOR_BUFFER_BIT,
                    GL_LINEAR);
  gl::Framebuffer::BindDefault();
  gl::CheckErrors("SkyRenderer::BlitDisplayToDefault");
}

std::vector<float> SkyRenderer::ReadLinearRgba() const {
  if (!hdr_) return {};
  std::vector<float> pixels = gl::ReadPixelsRgba(hdr_target_, 0, 0, 0, hdr_.width(), hdr_.height());
  FlipRows(pixels, static_cast<std::size_t>(hdr_.width()) * 4, hdr_.height());
  return pixels;
}

std::vector<std::uint8_t> SkyRenderer::ReadDisplayRgba8() const {
  if (!display_) return {};
  const int width = display_.width();
  const int height = display_.height();
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  GLint alignment = 4;
  glGetIntegerv(GL_PACK_ALIGNMENT, &alignment);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  display_target_.Bind();
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  gl::Framebuffer::BindDefault();
  glPixelStorei(GL_PACK_ALIGNMENT, alignment);
  gl::CheckErrors("SkyRenderer::ReadDisplayRgba8");
  FlipRows(pixels, static_cast<std::size_t>(width) * 4, height);
  return pixels;
}

}  // namespace sky::render
