// SkyRenderer: shader variants from the scene, the uniform block, the LUT passes and what they were built
// for, the terrain, sky and tone-map passes, and readback.
#include "renderer/sky_renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <span>
#include <string_view>

#include <glm/geometric.hpp>

#include "renderer/core/exposure.h"
#include "renderer/core/geometry.h"
#include "renderer/core/scene_fields.h"
#include "renderer/core/sky_regions.h"
#include "renderer/core/sun_disk.h"
#include "renderer/gl/embedded_shaders.h"
#include "renderer/gl/readback.h"
#include "renderer/render_size.h"
#include "renderer/sampler_binding.h"
#include "renderer/silhouette_band.h"

namespace sky::render {
namespace {

constexpr GLuint kSkyParamsBinding = 0;
// Listed first by every program that includes atmosphere_common.glsl: SharedConstantsGlsl().
const std::string kConstants(kSharedConstantsChunk);

// ---- The pass table. Every pass a Render may run, in order: its shader, what it reads (samplers) and
// writes, and what makes it run. The LUT passes (the five after the shadow map) are run by one loop from this
// table (SkyRenderer::UpdateLuts); the frame passes run every frame their scene needs them.
enum class RunsWhen {
  kAtmosphereChanges,         // the atmosphere or the variant (defines) changed
  kViewChanges,               // ... or the camera's position, the sun or the view samples
  kViewOrOrientationChanges,  // ... or the camera's orientation, field of view or aspect
  kEveryFrame,
};

struct PassSpec {
  const char* name;
  const char* fragment;             // the LUT method's fragment shader (resources/shaders)
  const char* raymarch_fragment;    // the raymarch's, or nullptr where the raymarch does not run the pass
  std::vector<std::string> reads;   // the sampler uniforms it may read: textures of earlier passes
  std::vector<std::string> writes;  // LUT passes: the samplers their textures are read through later
  RunsWhen runs_when;
  std::vector<std::string> ignores;  // LUT passes: defines their content does not depend on
};

const std::vector<PassSpec>& PassTable() {
  // clang-format off
  static const std::vector<PassSpec> table = {
      // The sun's depth map of the terrain (both methods; terrain drawn with render.terrain_shadows or
      // light_shafts and a sun that can light it), cascade by cascade when its light, the terrain or the
      // view's orientation changed or the camera moved 4 of its texels (TerrainShadowKey). First: the
      // aerial-perspective volume's shafts read it.
      {kTerrainShadowPass, "terrain_shadow.frag.glsl", "terrain_shadow.frag.glsl", {}, {"terrain_shadow_map"},
       RunsWhen::kViewOrOrientationChanges, {}},
      // The raymarch runs the transmittance and sky irradiance passes too, with the LUT method's variant:
      // its ground's sky light.
      {kTransmittancePass, "transmittance_lut.frag.glsl", "transmittance_lut.frag.glsl", {}, {"transmittance_lut"},
       RunsWhen::kAtmosphereChanges, {"TRANSMITTANCE_LUT", "MULTIPLE_SCATTERING", "TERRAIN_SHAFTS"}},
      // Reads the sky irradiance LUT of the round before (zero in the first): the ground's light from the sky.
      // Its rounds' variant (GROUND_UPDATE) reads the full pass's parts of the sum from its other outputs.
      {kMultipleScatteringPass, "multiple_scattering_lut.frag.glsl", nullptr,
       {"transmittance_lut", "sky_irradiance_lut", "multiple_scattering_sun", "multiple_scattering_transfer"},
       {"multiple_scattering_lut", "multiple_scattering_sun", "multiple_scattering_transfer"},
       RunsWhen::kAtmosphereChanges, {"MULTIPLE_SCATTERING", "TERRAIN_SHAFTS"}},
      // Both methods (the raymarch's has no higher orders).
      {kSkyIrradiancePass, "sky_irradiance_lut.frag.glsl", "sky_irradiance_lut.frag.glsl",
       {"transmittance_lut", "multiple_scattering_lut"}, {"sky_irradiance_lut"}, RunsWhen::kAtmosphereChanges,
       {"TERRAIN_SHAFTS"}},
      {kSkyViewPass, "sky_view_lut.frag.glsl", nullptr, {"transmittance_lut", "multiple_scattering_lut"},
       {"sky_view_lut"}, RunsWhen::kViewChanges, {"TERRAIN_SHAFTS"}},
      // With light shafts (TERRAIN_SHAFTS) it reads the shadow map, and is rebuilt when the map is. Two
      // draws: each froxel's piece of its ray, then the pieces summed from the camera (aerial_scan.frag.glsl,
      // reading the first draw's atlases, aerial_piece_*).
      {kAerialPerspectivePass, "aerial_perspective.frag.glsl", nullptr,
       {"transmittance_lut", "multiple_scattering_lut", "terrain_shadow_map", "aerial_piece_inscatter",
        "aerial_piece_transmittance", "aerial_piece_shaft_loss"},
       {"aerial_inscatter", "aerial_transmittance", "aerial_shaft_loss"}, RunsWhen::kViewOrOrientationChanges, {}},
      // The terrain's distance and normal per pixel (nearest first by the depth test), nothing lit.
      {kTerrainPass, "terrain.frag.glsl", "terrain.frag.glsl", {}, {"terrain_distance", "terrain_normal"},
       RunsWhen::kEveryFrame, {}},
      // The lit terrain surface and the air in front of it, once per covered pixel (the sun's
      // transmittance from the LUT with that method).
      {kAerialCompositePass, "aerial_composite.frag.glsl", "aerial_composite.frag.glsl",
       {"terrain_distance", "terrain_normal", "transmittance_lut", "multiple_scattering_lut", "aerial_inscatter",
        "aerial_transmittance", "terrain_shadow_map", "sky_irradiance_lut"},
       {}, RunsWhen::kEveryFrame, {}},
      // The sky and the planet's ground where no terrain is (stencil 0).
      {kSkyPass, "sky_lut.frag.glsl", "sky_raymarch.frag.glsl",
       {"transmittance_lut", "multiple_scattering_lut", "sky_view_lut", "sky_irradiance_lut", "terrain_shadow_map",
        "aerial_shaft_loss"},
       {}, RunsWhen::kEveryFrame, {}},
      // The terrain's silhouette against the sky smoothed (render.antialias): reads a copy of the image.
      {kAntialiasPass, "antialias.frag.glsl", "antialias.frag.glsl",
       {"hdr_unfiltered", "terrain_distance"}, {},
       RunsWhen::kEveryFrame, {}},
      // Auto exposure (and the editor's histogram): the HDR image's log2 luminance in blocks, read back.
      {kExposurePass, "exposure.frag.glsl", "exposure.frag.glsl", {"hdr_image"}, {}, RunsWhen::kEveryFrame, {}},
      {kTonemapPass, "tonemap.frag.glsl", "tonemap.frag.glsl", {"hdr_image"}, {}, RunsWhen::kEveryFrame, {}},
  };
  // clang-format on
  return table;
}

// Texture units by sampler name: 0 the HDR image (tone map), then one per LUT texture, the terrain's
// distance, the terrain's shadow map, the antialias pass's copy of the HDR image, the multiple-scattering
// pass's two extra outputs, the terrain's normal and the aerial-perspective pass's pieces (its first draw's
// atlases, which its second reads).
// clang-format off
constexpr std::array<const char*, 17> kSamplerUnits = {
    "hdr_image",          "transmittance_lut",    "multiple_scattering_lut", "sky_view_lut",
    "aerial_inscatter",   "aerial_transmittance", "terrain_distance",        "sky_irradiance_lut",
    "terrain_shadow_map", "aerial_shaft_loss",    "hdr_unfiltered",          "multiple_scattering_sun",
    "multiple_scattering_transfer", "terrain_normal", "aerial_piece_inscatter", "aerial_piece_transmittance",
    "aerial_piece_shaft_loss"};
// clang-format on

// The aerial-perspective pass's second draw: the froxels' pieces summed from the camera.
constexpr const char* kAerialScanFragment = "aerial_scan.frag.glsl";

// The table's LUT rows, in order (UpdateLuts' k): after the shadow map's.
constexpr std::size_t kFirstLutRow = 1;
const PassSpec& LutPass(std::size_t k) { return PassTable()[kFirstLutRow + k]; }
constexpr GLuint kShadowParamsBinding = 1;

// The chunk of the terrain's shadow map, for the programs whose variant reads it.
void AddShadowChunk(std::vector<std::string>& chunks, const gl::Defines& defines) {
  if (defines.count("TERRAIN_SHADOW") != 0 || defines.count("TERRAIN_SHAFTS") != 0) {
    chunks.emplace_back("terrain_shadow.glsl");
  }
}

const PassSpec& Pass(std::string_view name) {
  for (const PassSpec& pass : PassTable()) {
    if (name == pass.name) return pass;
  }
  throw std::logic_error("no pass \"" + std::string(name) + "\" in the pass table");
}

// The index (UpdateLuts' k) of the LUT that the pass `name` writes.
std::size_t LutIndex(std::string_view name) {
  return static_cast<std::size_t>(&Pass(name) - &PassTable()[kFirstLutRow]);
}

GLuint SamplerUnit(std::string_view sampler) {
  for (std::size_t unit = 0; unit < kSamplerUnits.size(); ++unit) {
    if (sampler == kSamplerUnits[unit]) return static_cast<GLuint>(unit);
  }
  throw gl::GlError("no texture unit for sampler \"" + std::string(sampler) + "\"");
}

bool IsZero(const core::Rgb& value) { return value == core::Rgb(0.0); }

// The defines every pass of a scene shares: the Mie phase, and the terms a scene leaves out (unless the
// overrides ask for the full shader). The LUT method adds TRANSMITTANCE_LUT (the sun's transmittance
// from the LUT) and MULTIPLE_SCATTERING; the raymarch LIGHT_MARCH.
gl::Defines SceneDefines(const core::Scene& scene, const RendererOverrides& overrides) {
  gl::Defines defines;
  const core::Atmosphere& atmosphere = scene.atmosphere;
  if (atmosphere.mie.phase == core::MiePhase::kHenyeyGreenstein) defines["MIE_PHASE_HG"] = "";
  if (!overrides.full_variants) {
    if (IsZero(atmosphere.mie.scattering_per_km) && IsZero(atmosphere.mie.absorption_per_km)) {
      defines["NO_MIE"] = "";
    }
    if (IsZero(atmosphere.ozone.absorption_per_km)) defines["NO_OZONE"] = "";
  }
  if (scene.render.method == core::Method::kLut) {
    defines["TRANSMITTANCE_LUT"] = "";
    if (scene.render.multiple_scattering) defines["MULTIPLE_SCATTERING"] = "";
  } else if (scene.render.light_samples > 0) {
    defines["LIGHT_MARCH"] = "";
  }
  return defines;
}

// True when the planet hides the whole sun disk from the camera: the sun's centre lies more than its
// angular radius below the horizon, whose zenith angle is pi - asin(R / r).
bool PlanetHidesSun(const core::Scene& scene, const SkyParams& params) {
  const glm::dvec3 from_center(params.camera_from_center_km);
  const double r0 = glm::length(from_center);
  const glm::dvec3 sun = core::DirectionFromAngles(scene.sun.elevation_deg, scene.sun.azimuth_deg);
  const double sun_zenith = std::acos(core::ClampCos(glm::dot(from_center / r0, sun)));
  const double planet_radius = std::asin(std::min(scene.atmosphere.planet.radius_km / r0, 1.0));
  return sun_zenith > core::kPi - planet_radius + core::Radians(scene.sun.angular_radius_deg);
}

// Which of the sky pass's programs (core/sky_regions.h): the whole one over the full screen (equirect
// images, RendererOverrides::whole_sky_pass) or over the ground's cone, the sun's cone without the ground's
// code, the open sky with neither.
enum class SkyRegion { kWhole, kGround, kSun, kOpenSky };

// The sky pass: the raymarch, or the LUT method's (sky-view LUT or direct march).
gl::ProgramKey SkyProgramKey(gl::Defines defines, bool lut, bool sky_view, bool sun_disk,
                             SkyRegion region = SkyRegion::kWhole) {
  if (region == SkyRegion::kOpenSky) sun_disk = false;
  if (region == SkyRegion::kSun || region == SkyRegion::kOpenSky) defines["SKY_NO_GROUND"] = "";
  if (sun_disk) defines["SUN_DISK"] = "";
  if (lut && sky_view) defines["SKY_VIEW_LUT"] = "";
  const PassSpec& pass = Pass(kSkyPass);
  std::vector<std::string> fragment = {kConstants, "atmosphere_common.glsl"};
  if (lut) fragment.emplace_back("lut_common.glsl");
  if (sun_disk) fragment.emplace_back("sun_disk.glsl");
  AddShadowChunk(fragment, defines);
  fragment.emplace_back(lut ? pass.fragment : pass.raymarch_fragment);
  if (region == SkyRegion::kGround || region == SkyRegion::kSun) {
    std::vector<std::string> vertex = {kConstants, "atmosphere_common.glsl"};
    if (lut) vertex.emplace_back("lut_common.glsl");  // what atmosphere_common.glsl's variant calls
    AddShadowChunk(vertex, defines);
    vertex.emplace_back("sky_region.vert.glsl");
    return {std::move(vertex), std::move(fragment), defines};
  }
  return {{"fullscreen.vert.glsl"}, std::move(fragment), defines};
}

// The sky pass's ground mask over the ground region's triangles (sky_ground_mask.frag.glsl).
gl::ProgramKey SkyGroundMaskKey(gl::Defines defines) {
  std::vector<std::string> vertex = {kConstants, "atmosphere_common.glsl", "lut_common.glsl"};
  AddShadowChunk(vertex, defines);
  vertex.emplace_back("sky_region.vert.glsl");
  std::vector<std::string> fragment = {kConstants, "atmosphere_common.glsl", "lut_common.glsl"};
  AddShadowChunk(fragment, defines);
  fragment.emplace_back("sky_ground_mask.frag.glsl");
  return {std::move(vertex), std::move(fragment), defines};
}

// The directions (camera-relative, float) of the sky pass's regions: the ground's cone (its core, whose rays
// all hit the sphere, then its band: core::SplitConeTriangles), then the sun's (with `sun_disk`);
// `ground_inner_vertices` and `ground_vertices` say where the core and the cone end. Margins: two pixels at the image's centre (where
// a perspective pixel subtends the largest angle) plus 1e-4 rad for the shaders' float ground test (its
// error near the ground is about 2e-5 rad); the sun's cone holds the drawn disk (at least
// kSunDiskMinRadiusPixels), its half-pixel edge and the derivative's neighbours.
std::vector<glm::vec3> SkyRegionDirections(const core::Scene& scene, const SkyParams& params, int width, int height,
                                           bool sun_disk, std::size_t* ground_inner_vertices,
                                           std::size_t* ground_vertices) {
  const double pixel_rad = std::max(2.0 * glm::length(glm::dvec3(params.camera_right)) / width,
                                    2.0 * glm::length(glm::dvec3(params.camera_up)) / height);
  const double margin = 2.0 * pixel_rad + 1e-4;
  const core::Cone ground =
      core::GroundCone(glm::dvec3(params.camera_from_center_km), scene.atmosphere.planet.radius_km, margin);
  // Its core, the same margin inside the sphere's cone, holds only rays that hit it; the band beyond, the
  // rays near the horizon either way.
  std::vector<glm::dvec3> directions = core::SplitConeTriangles(ground.axis, ground.half_angle_rad - 2.0 * margin,
                                                                ground.half_angle_rad, ground_inner_vertices);
  *ground_vertices = directions.size();
  if (sun_disk) {
    const double disk_rad =
        std::max(core::Radians(scene.sun.angular_radius_deg), core::kSunDiskMinRadiusPixels * pixel_rad);
    const std::vector<glm::dvec3> sun =
        core::ConeTriangles(glm::dvec3(params.sun_direction), disk_rad + 4.0 * pixel_rad, 16);
    directions.insert(directions.end(), sun.begin(), sun.end());
  }
  return {directions.begin(), directions.end()};
}

// The terrain pass: each pixel's distance and normal (the composite lights them). TERRAIN_SHADOW only names
// the frame's terrain variant (the composite's shading reads the map); the pass's shaders do not use it.
gl::ProgramKey TerrainProgramKey(gl::Defines defines, bool lut, bool reversed_z, bool shadow) {
  defines.erase("MULTIPLE_SCATTERING");
  defines.erase("TERRAIN_SHAFTS");  // the surface only: no view march
  defines[reversed_z ? "REVERSED_Z" : "LOG_DEPTH"] = "";
  if (shadow) defines["TERRAIN_SHADOW"] = "";
  const PassSpec& pass = Pass(kTerrainPass);
  std::vector<std::string> vertex = {kConstants, "atmosphere_common.glsl"};
  std::vector<std::string> fragment = {kConstants, "atmosphere_common.glsl"};
  if (lut) {
    vertex.emplace_back("lut_common.glsl");
    fragment.emplace_back("lut_common.glsl");
  }
  vertex.emplace_back("terrain.vert.glsl");
  fragment.emplace_back(lut ? pass.fragment : pass.raymarch_fragment);
  return {std::move(vertex), std::move(fragment), defines};
}

// The terrain_shadow pass: the mesh projected along the sun, depth only.
gl::ProgramKey TerrainShadowProgramKey() {
  return {{"terrain_shadow.glsl", "terrain_shadow.vert.glsl"}, {Pass(kTerrainShadowPass).fragment}, {}};
}

// The aerial-perspective composite's draws (aerial_composite.frag.glsl): the view march (the raymarch's
// pixels, and the LUT method's beyond the volume) and the froxel volume (the LUT method's nearer pixels);
// both light the surface, reading the terrain's shadow map with `shadow` (TERRAIN_SHADOW).
enum class CompositeDraw { kMarch, kVolume };

gl::ProgramKey AerialCompositeProgramKey(gl::Defines defines, bool lut, CompositeDraw draw, bool shadow) {
  const PassSpec& pass = Pass(kAerialCompositePass);
  if (draw == CompositeDraw::kVolume) defines["AERIAL_PERSPECTIVE"] = "";
  // The volume's draw reads the shafts baked into the volume; only the march marches through the map.
  if (draw != CompositeDraw::kMarch) defines.erase("TERRAIN_SHAFTS");
  if (shadow) defines["TERRAIN_SHADOW"] = "";
  std::vector<std::string> fragment = {kConstants, "atmosphere_common.glsl"};
  if (lut) fragment.emplace_back("lut_common.glsl");
  AddShadowChunk(fragment, defines);
  fragment.emplace_back("terrain_albedo.glsl");
  fragment.emplace_back(lut ? pass.fragment : pass.raymarch_fragment);
  return {{"fullscreen.vert.glsl"}, std::move(fragment), defines};
}

// A LUT writer pass: the full-screen triangle and `fragment` after the common chunks.
gl::ProgramKey LutPassKey(const char* fragment, gl::Defines defines) {
  std::vector<std::string> chunks = {kConstants, "atmosphere_common.glsl", "lut_common.glsl"};
  AddShadowChunk(chunks, defines);
  chunks.emplace_back(fragment);
  return {{"fullscreen.vert.glsl"}, std::move(chunks), std::move(defines)};
}

// The uniforms of terrain_albedo.glsl from the scene's terrain (the program in use).
void SetTerrainAlbedoUniforms(const gl::Program& program, const core::Terrain& terrain) {
  const auto f = [](double value) { return static_cast<float>(value); };
  const core::Rgb& rock = terrain.rock_albedo;
  const core::Rgb& snow = terrain.snow_albedo;
  program.SetVec4("terrain_rock", f(rock.r), f(rock.g), f(rock.b), f(terrain.rock_slope_deg));
  program.SetVec4("terrain_snow", f(snow.r), f(snow.g), f(snow.b), f(terrain.snow_max_slope_deg));
  program.SetVec4("terrain_snow_line", f(terrain.snow_line_km), f(terrain.snow_band_km), 0.0f, 0.0f);
}

// "A B C" for a define set.
std::string DefinesText(const gl::Defines& defines) {
  std::string text;
  for (const auto& [name, value] : defines) {
    text += (text.empty() ? "" : " ") + name + (value.empty() ? "" : "=" + value);
  }
  return text;
}

gl::ProgramKey TonemapProgramKey(core::Tonemap tonemap, ViewMode view) {
  gl::ProgramKey key{{"fullscreen.vert.glsl"}, {Pass(kTonemapPass).fragment}, {}};
  if (view == ViewMode::kFalseColour) {
    key.defines["FALSE_COLOUR"] = "";
    key.defines["FALSE_COLOUR_MIDDLE_GREY"] = std::to_string(core::kMiddleGrey);
    key.defines["FALSE_COLOUR_DARK_STOPS"] = std::to_string(kFalseColourDarkStops);
  }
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

gl::ProgramKey AntialiasProgramKey() {
  return {{"fullscreen.vert.glsl"}, {Pass(kAntialiasPass).fragment}, {}};
}

gl::ProgramKey ExposureProgramKey() { return {{"fullscreen.vert.glsl"}, {Pass(kExposurePass).fragment}, {}}; }

}  // namespace

const char* ProjectionName(Projection projection) {
  return projection == Projection::kEquirect ? "equirect" : "perspective";
}

const char* MethodName(core::Method method) { return core::MethodText(method).data(); }

SkyRenderer::SkyRenderer()
    : programs_([](std::string_view path) {
        return path == kSharedConstantsChunk ? SharedConstantsGlsl() : std::string(gl::EmbeddedShader(path));
      }),
      empty_(gl::VertexArray::Create("sky fullscreen")),
      sky_regions_(gl::Buffer::Create("sky regions")),
      sky_regions_array_(gl::VertexArray::Create("sky regions")),
      params_(gl::UniformBuffer<SkyParams>::Create("SkyParams")),
      shadow_params_(gl::UniformBuffer<ShadowParams>::Create("ShadowParams")) {}

void SkyRenderer::EnsureTargets(int width, int height) {
  if (hdr_ && hdr_.width() == width && hdr_.height() == height) return;
  hdr_ = gl::Texture::Create2D("sky hdr", width, height, gl::TextureFormat::kRGBA32F);
  hdr_.SetFilter(GL_NEAREST);
  terrain_distance_ = gl::Texture::Create2D("terrain distance", width, height, gl::TextureFormat::kR32F);
  terrain_distance_.SetFilter(GL_NEAREST);
  terrain_normal_ = gl::Texture::Create2D("terrain normal", width, height, gl::TextureFormat::kRGBA32F);
  terrain_normal_.SetFilter(GL_NEAREST);
  // 32-bit float depth: reversed-Z keeps a relative precision of ~6e-8 at every distance.
  depth_stencil_ = gl::Renderbuffer::Create("sky depth stencil", GL_DEPTH32F_STENCIL8, width, height);
  hdr_target_ = gl::Framebuffer::Create("sky hdr target");
  hdr_target_.AttachColor(0, hdr_);
  hdr_target_.AttachRenderbuffer(GL_DEPTH_STENCIL_ATTACHMENT, depth_stencil_);
  hdr_target_.CheckComplete();
  terrain_target_ = gl::Framebuffer::Create("terrain target");
  terrain_target_.AttachColor(0, terrain_distance_);
  terrain_target_.AttachColor(1, terrain_normal_);
  terrain_target_.AttachRenderbuffer(GL_DEPTH_STENCIL_ATTACHMENT, depth_stencil_);
  terrain_target_.CheckComplete();
  hdr_unfiltered_ = gl::Texture::Create2D("sky hdr unfiltered", width, height, gl::TextureFormat::kRGBA32F);
  hdr_unfiltered_.SetFilter(GL_NEAREST);
  hdr_unfiltered_target_ = gl::Framebuffer::Create("sky hdr unfiltered target");
  hdr_unfiltered_target_.AttachColor(0, hdr_unfiltered_);
  hdr_unfiltered_target_.CheckComplete();
  display_ = gl::Texture::Create2D("sky display", width, height, gl::TextureFormat::kRGBA8);
  display_target_ = gl::Framebuffer::Create("sky display target");
  display_target_.AttachColor(0, display_);
  display_target_.CheckComplete();
  exposure_block_ = std::max(1, (std::max(width, height) + kExposureTargetMax - 1) / kExposureTargetMax);
  exposure_measure_ =
      gl::Texture::Create2D("exposure log2 luminance", (width + exposure_block_ - 1) / exposure_block_,
                            (height + exposure_block_ - 1) / exposure_block_, gl::TextureFormat::kR32F);
  exposure_measure_.SetFilter(GL_NEAREST);
  exposure_target_ = gl::Framebuffer::Create("exposure target");
  exposure_target_.AttachColor(0, exposure_measure_);
  exposure_target_.CheckComplete();
}

void SkyRenderer::MeasureExposure(const gl::Program& program) {
  const int width = exposure_measure_.width();
  const int height = exposure_measure_.height();
  {
    const auto scope = timer_.Measure(kExposurePass);
    exposure_target_.Bind();
    glViewport(0, 0, width, height);
    program.Use();
    BindSamplers(program, kExposurePass);
    program.SetInt("block", exposure_block_);
    gl::DrawFullscreenTriangle(empty_);
  }
  // A few KiB back to the CPU (at most kExposureTargetMax^2 floats): the histogram needs every value.
  GLint alignment = 4;
  glGetIntegerv(GL_PACK_ALIGNMENT, &alignment);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  std::vector<float> log2_luminance(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  glReadPixels(0, 0, width, height, GL_RED, GL_FLOAT, log2_luminance.data());
  glPixelStorei(GL_PACK_ALIGNMENT, alignment);
  exposure_.histogram = core::HistogramOfLog2(log2_luminance);
  exposure_.mean_log2_luminance = core::TrimmedMeanLog2(exposure_.histogram);
  exposure_.measured = true;
  report_.ran.emplace_back(kExposurePass);
}

namespace {

// The atlas a 3D LUT of `depth` slices is drawn into: columns x rows of slices, the fewest columns from
// about the square root that fill the rows exactly (32 slices: 8 x 4).
glm::ivec2 AtlasCells(int depth) {
  int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(depth))));
  while (depth % columns != 0) ++columns;
  return {columns, depth / columns};
}

// llvmpipe (Mesa's software rasterizer, this project's reference machine) shades each 64 x 64 tile of a
// target on one thread: a LUT that fits in one tile (the multiple-scattering LUT's 32 x 32, the sky
// irradiance LUT's 64 x 16 and its ground row) was drawn by one thread while the others waited (measured
// with LP_NUM_THREADS 1 and 2: the same time, docs/performance.md). Those two are drawn as kLutBlocks blocks
// of their rows (of their columns when fewer rows are drawn than blocks), each in its own tile of an atlas,
// then copied into the texture: the same texels with the same values.
constexpr int kTileTexels = 64;
constexpr int kLutBlocks = 4;

// A block of a 2D LUT's texels, [x, x + width) x [y, y + height), drawn at (atlas_x, 0) of its atlas.
struct LutBlock {
  int x;
  int y;
  int width;
  int height;
  int atlas_x;
};

int TileStride(int width) { return kTileTexels * ((width + kTileTexels - 1) / kTileTexels); }

// The blocks of the LUT's width x rows texels from (x0, y0).
std::vector<LutBlock> LutBlocks(int x0, int y0, int width, int rows) {
  std::vector<LutBlock> blocks;
  if (rows >= kLutBlocks) {
    const int step = (rows + kLutBlocks - 1) / kLutBlocks;
    for (int y = 0; y < rows; y += step) {
      blocks.push_back(
          {x0, y0 + y, width, std::min(step, rows - y), static_cast<int>(blocks.size()) * TileStride(width)});
    }
  } else {
    const int step = (width + kLutBlocks - 1) / kLutBlocks;
    for (int x = 0; x < width; x += step) {
      blocks.push_back(
          {x0 + x, y0, std::min(step, width - x), rows, static_cast<int>(blocks.size()) * TileStride(step)});
    }
  }
  return blocks;
}

// The blocks of a `width`-texel-wide LUT's rows [0, rows).
std::vector<LutBlock> LutBlocks(int width, int rows) { return LutBlocks(0, 0, width, rows); }

// The atlas that holds every layout of LutBlocks for a width x height LUT.
glm::ivec2 LutBlockAtlas(int width, int height) {
  return {kLutBlocks * TileStride(width),
          std::max((height + kLutBlocks - 1) / kLutBlocks, std::min(height, kLutBlocks - 1))};
}

bool DrawnInBlocks(std::string_view pass) {
  return pass == kMultipleScatteringPass || pass == kSkyIrradiancePass;
}

// Copies the blocks from the target's atlas (its framebuffer, bound) into its 2D textures.
void CopyLutBlocks(GLuint framebuffer, const std::vector<gl::Texture>& textures,
                   const std::vector<LutBlock>& blocks) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
  for (std::size_t output = 0; output < textures.size(); ++output) {
    glReadBuffer(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(output));
    glBindTexture(GL_TEXTURE_2D, textures[output].id());
    for (const LutBlock& b : blocks)
      glCopyTexSubImage2D(GL_TEXTURE_2D, 0, b.x, b.y, b.atlas_x, 0, b.width, b.height);
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
}

// Each LUT's texels (width, height, depth) in the pass table's order.
std::array<glm::ivec3, 5> LutExtents(const LutSizes& sizes) {
  return {glm::ivec3(sizes.transmittance_width, sizes.transmittance_height, 1),
          glm::ivec3(sizes.multiple_scattering, sizes.multiple_scattering, 1),
          glm::ivec3(sizes.sky_irradiance_width, sizes.sky_irradiance_height, 1),
          glm::ivec3(sizes.sky_view_width, sizes.sky_view_height, 1), glm::ivec3(sizes.aerial_perspective)};
}

}  // namespace

void SkyRenderer::EnsureLutTargets() {
  if (!luts_[0].textures.empty()) return;
  const std::array<glm::ivec3, kLutCount> extents = LutExtents(built_lut_sizes_);
  for (std::size_t k = 0; k < kLutCount; ++k) {
    const PassSpec& pass = LutPass(k);
    LutTarget& lut = luts_[k];
    lut.framebuffer = gl::Framebuffer::Create(pass.name);
    for (std::size_t output = 0; output < pass.writes.size(); ++output) {
      const glm::ivec3 e = extents[k];
      const std::string& label = pass.writes[output];
      if (e.z == 1 && DrawnInBlocks(pass.name)) {
        lut.blocks = true;
        lut.textures.push_back(gl::Texture::Create2D(label, e.x, e.y, gl::TextureFormat::kRGBA32F));
        const glm::ivec2 atlas = LutBlockAtlas(e.x, e.y);
        lut.atlas.push_back(
            gl::Texture::Create2D(label + " blocks", atlas.x, atlas.y, gl::TextureFormat::kRGBA32F));
        lut.framebuffer.AttachColor(static_cast<int>(output), lut.atlas.back());
      } else if (e.z == 1) {
        lut.textures.push_back(gl::Texture::Create2D(label, e.x, e.y, gl::TextureFormat::kRGBA32F));
        lut.framebuffer.AttachColor(static_cast<int>(output), lut.textures.back());
      } else {
        // A 3D LUT is drawn into a 2D atlas of its slices' pieces, summed into a second (DrawLutPass),
        // which is copied into the texture.
        lut.textures.push_back(gl::Texture::Create3D(label, e.x, e.y, e.z, gl::TextureFormat::kRGBA32F));
        const glm::ivec2 cells = AtlasCells(e.z);
        lut.atlas.push_back(gl::Texture::Create2D(label + " pieces", e.x * cells.x, e.y * cells.y,
                                                  gl::TextureFormat::kRGBA32F));
        lut.framebuffer.AttachColor(static_cast<int>(output), lut.atlas.back());
        if (!lut.scan_framebuffer) lut.scan_framebuffer = gl::Framebuffer::Create(std::string(pass.name) + " sum");
        lut.scan_atlas.push_back(gl::Texture::Create2D(label + " atlas", e.x * cells.x, e.y * cells.y,
                                                       gl::TextureFormat::kRGBA32F));
        lut.scan_framebuffer.AttachColor(static_cast<int>(output), lut.scan_atlas.back());
      }
    }
    lut.framebuffer.CheckComplete();
    if (lut.scan_framebuffer) lut.scan_framebuffer.CheckComplete();
    // Zero until first written: a pass may read a LUT that its scene does not need (the sky irradiance
    // under a black ground, times the albedo 0), and undefined texels could hold NaN.
    ClearLut(lut);
  }
}

LutSizes LutSizes::Scaled(double factor) const {
  const auto scale = [factor](int size) { return std::max(4, static_cast<int>(std::lround(size * factor))); };
  // The sky-view LUT's rows split evenly at the horizon: an even height.
  const int sky_view_height = 2 * std::max(2, static_cast<int>(std::lround(sky_view_height_half() * factor)));
  return {scale(transmittance_width),  scale(transmittance_height),  scale(multiple_scattering),
          scale(sky_irradiance_width), scale(sky_irradiance_height), scale(sky_view_width),
          sky_view_height,             scale(aerial_perspective)};
}

void SkyRenderer::InvalidateLuts() {
  for (LutTarget& lut : luts_) lut.built_for.reset();
}

void SkyRenderer::BindSamplers(const gl::Program& program, std::string_view pass) const {
  // The pass table lists what each pass reads: a program reading anything else is a table out of date.
  const std::vector<std::string>& reads = Pass(pass).reads;
  for (const std::string& sampler : program.samplers()) {
    if (std::find(reads.begin(), reads.end(), sampler) == reads.end()) {
      throw gl::GlError("pass " + std::string(pass) + ": program " + program.label() + " reads sampler \"" +
                        sampler + "\", which its row of the pass table does not list");
    }
  }
  render::BindSamplers(
      program,
      [this](std::string_view sampler) -> const gl::Texture* {
        if (sampler == "hdr_image") return &hdr_;
        if (sampler == "terrain_distance") return &terrain_distance_;
        if (sampler == "terrain_normal") return &terrain_normal_;
        if (sampler == "terrain_shadow_map") return &shadow_map_;
        if (sampler == "hdr_unfiltered") return &hdr_unfiltered_;
        // The aerial-perspective pass's first draw's atlases (aerial_piece_X for its output aerial_X).
        constexpr std::string_view kPiece = "aerial_piece_";
        if (sampler.starts_with(kPiece)) {
          const std::vector<std::string>& writes = Pass(kAerialPerspectivePass).writes;
          const auto output =
              std::find(writes.begin(), writes.end(), "aerial_" + std::string(sampler.substr(kPiece.size())));
          const std::vector<gl::Texture>& atlas = luts_[LutIndex(kAerialPerspectivePass)].atlas;
          const auto o = static_cast<std::size_t>(output - writes.begin());
          return o < atlas.size() ? &atlas[o] : nullptr;
        }
        for (std::size_t k = 0; k < kLutCount; ++k) {
          const std::vector<std::string>& writes = LutPass(k).writes;
          for (std::size_t output = 0; output < writes.size() && output < luts_[k].textures.size();
               ++output) {
            if (sampler == writes[output]) return &luts_[k].textures[output];
          }
        }
        return nullptr;
      },
      SamplerUnit);
}

void SkyRenderer::DrawLutPass(const gl::Program& program, const char* pass, LutTarget& target, int width,
                              int height, int depth, int rows, const gl::Program* scan, const gl::Program* above,
                              int above_row, int column_first, int column_count) {
  const auto scope = timer_.Measure(pass);
  const glm::ivec2 cells = depth == 1 ? glm::ivec2(1) : AtlasCells(depth);
  const auto use = [&](const gl::Program& p) {
    p.Use();
    gl::BindUniformBlock(p, "SkyParams", kSkyParamsBinding, params_);
    gl::BindUniformBlock(p, "ShadowParams", kShadowParamsBinding, shadow_params_);
    BindSamplers(p, pass);
    p.SetVec4("lut_size", static_cast<float>(width), static_cast<float>(height), static_cast<float>(depth),
              static_cast<float>(cells.x));
  };
  use(program);
  target.framebuffer.Bind();
  if (target.blocks) {
    // One draw a block, each in its own tile (LutBlocks), its fragments offset to their texels; with a
    // column range, the first row whole and the rows above over the range alone (each set copied out of
    // the tiles before the next is drawn into them).
    const int drawn_rows = rows > 0 ? std::min(rows, height) : height;
    std::vector<std::vector<LutBlock>> sets;
    if (column_count > 0 && drawn_rows > 1) {
      sets.push_back(LutBlocks(width, 1));
      sets.push_back(LutBlocks(column_first, 1, column_count, drawn_rows - 1));
    } else {
      sets.push_back(LutBlocks(width, drawn_rows));
    }
    for (const std::vector<LutBlock>& blocks : sets) {
      for (const LutBlock& b : blocks) {
        glViewport(b.atlas_x, 0, b.width, b.height);
        program.SetVec4("lut_texel_offset", static_cast<float>(b.x - b.atlas_x), static_cast<float>(b.y), 0.0f,
                        0.0f);
        gl::DrawFullscreenTriangle(empty_);
      }
      CopyLutBlocks(target.framebuffer.id(), target.textures, blocks);
    }
  } else if (depth > 1 && rows > 0 && rows < height) {
    // Each slice's first `rows` rows: those below above_row with `program`, the rest with `above` (when
    // given), each a scissored band across a row of the atlas's cells.
    glViewport(0, 0, width * cells.x, height * cells.y);
    glEnable(GL_SCISSOR_TEST);
    const int split = above != nullptr ? std::clamp(above_row, 0, rows) : rows;
    for (const bool upper : {false, true}) {
      const int first = upper ? split : 0;
      const int count = upper ? rows - split : split;
      if (count <= 0) continue;
      if (upper) use(*above);
      for (int cell_row = 0; cell_row < cells.y; ++cell_row) {
        glScissor(0, cell_row * height + first, width * cells.x, count);
        gl::DrawFullscreenTriangle(empty_);
      }
    }
    glDisable(GL_SCISSOR_TEST);
  } else {
    glViewport(0, 0, width * cells.x, rows > 0 && depth == 1 ? std::min(rows, height) : height * cells.y);
    gl::DrawFullscreenTriangle(empty_);
  }
  if (depth > 1) {
    // A 3D LUT: every slice in one draw into the atlas, its pieces summed by the scan into the second
    // atlas, then each slice copied into the 3D texture. Drawn one slice a draw (one layer attached each),
    // each 32 x 32 slice was a scene of its own for llvmpipe, a single tile that one of its threads drew
    // while the others waited.
    if (scan == nullptr) throw std::logic_error(std::string("3D LUT pass ") + pass + " without its scan");
    scan->Use();
    BindSamplers(*scan, pass);
    scan->SetVec4("lut_size", static_cast<float>(width), static_cast<float>(height), static_cast<float>(depth),
                  static_cast<float>(cells.x));
    target.scan_framebuffer.Bind();
    if (rows > 0 && rows < height) {
      // The sums of the rows drawn; the rows above are 0 (rows > 0: what reads them there reads a 0).
      glEnable(GL_SCISSOR_TEST);
      const GLfloat zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
      for (int cell_row = 0; cell_row < cells.y; ++cell_row) {
        glScissor(0, cell_row * height, width * cells.x, rows);
        gl::DrawFullscreenTriangle(empty_);
        glScissor(0, cell_row * height + rows, width * cells.x, height - rows);
        for (std::size_t output = 0; output < target.scan_atlas.size(); ++output) {
          glClearBufferfv(GL_COLOR, static_cast<GLint>(output), zero);
        }
      }
      glDisable(GL_SCISSOR_TEST);
    } else {
      gl::DrawFullscreenTriangle(empty_);
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, target.scan_framebuffer.id());
    for (std::size_t output = 0; output < target.textures.size(); ++output) {
      glReadBuffer(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(output));
      glBindTexture(GL_TEXTURE_3D, target.textures[output].id());
      for (int slice = 0; slice < depth; ++slice) {
        glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, slice, (slice % cells.x) * width,
                            (slice / cells.x) * height, width, height);
      }
    }
    glBindTexture(GL_TEXTURE_3D, 0);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
  }
  report_.ran.emplace_back(pass);
}

void SkyRenderer::DrawTerrainShadow(const gl::Program& program, const core::TerrainShadowFrame& frame,
                                    const glm::dvec3& camera_km,
                                    const std::array<bool, core::kShadowCascades>& redraw) {
  if (!shadow_map_) {
    shadow_map_ = gl::Texture::Create2DArray("terrain shadow map", core::kShadowMapSize, core::kShadowMapSize,
                                             core::kShadowCascades, gl::TextureFormat::kDepth32F);
    shadow_map_.SetFilter(GL_LINEAR);  // with the comparison: bilinear percentage-closer filtering
    shadow_map_.SetDepthCompare(GL_LEQUAL);
    for (int c = 0; c < core::kShadowCascades; ++c) {
      gl::Framebuffer& target = shadow_targets_[static_cast<std::size_t>(c)];
      target = gl::Framebuffer::Create("terrain shadow cascade " + std::to_string(c));
      target.AttachDepthLayer(shadow_map_, c);
      target.CheckComplete();
    }
  }
  const auto scope = timer_.Measure(kTerrainShadowPass);
  program.Use();
  gl::BindUniformBlock(program, "ShadowParams", kShadowParamsBinding, shadow_params_);
  glViewport(0, 0, core::kShadowMapSize, core::kShadowMapSize);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glClearDepth(1.0);
  // Casters nearer the sun than the depth range still cast (clamped onto the near plane). Only the faces
  // turned away from the sun are drawn (u x v = sun: the sun-facing ones are counter-clockwise): a lit
  // slope then meets the depth of the hill's far side, not its own, so no bias is needed against acne
  // there; a constant offset of one depth unit covers the faces at the terminator (a slope-scaled one let
  // light leak under a low sun, where the far sides are nearly parallel to it: docs/conventions.md).
  glEnable(GL_DEPTH_CLAMP);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(0.0f, 1.0f);
  for (int c = 0; c < core::kShadowCascades; ++c) {
    if (!redraw[static_cast<std::size_t>(c)]) continue;
    shadow_targets_[static_cast<std::size_t>(c)].Bind();
    glClear(GL_DEPTH_BUFFER_BIT);
    program.SetInt("shadow_cascade", c);
    terrain_mesh_.DrawGroups([&](const core::TerrainMesh::Group& group) {
      return core::BoxCastsIntoShadowFrame(frame, camera_km, group.lo, group.hi, c);
    });
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glDisable(GL_DEPTH_CLAMP);
  glDisable(GL_DEPTH_TEST);
  report_.ran.emplace_back(kTerrainShadowPass);
}

void SkyRenderer::UpdateLuts(const core::Scene& scene, const SkyParams& params, const gl::Defines& defines,
                             bool sky_view, bool sky_half_only, bool terrain, bool shadow_changed) {
  // The sky irradiance lights the ground and the terrain (both methods); under a black ground it is
  // multiplied by 0.
  const bool lut = scene.render.method == core::Method::kLut;
  const bool sky_irradiance = scene.atmosphere.planet.ground_albedo != core::Rgb(0.0);
  const std::array<bool, kLutCount> needed = {lut || sky_irradiance, lut && scene.render.multiple_scattering,
                                              sky_irradiance, lut && sky_view, lut && terrain};
  const LutSizes sizes =
      scene.render.lut_scale == 1.0 ? lut_sizes_ : lut_sizes_.Scaled(scene.render.lut_scale);
  if (sizes != built_lut_sizes_) {
    built_lut_sizes_ = sizes;
    luts_ = {};  // EnsureLutTargets re-creates every LUT at the new sizes
  }
  const std::array<glm::ivec3, kLutCount> extents = LutExtents(built_lut_sizes_);
  // What each LUT would be built for now, and its program when it must be (built before the first timer).
  std::array<LutKey, kLutCount> keys;
  std::array<const gl::Program*, kLutCount> programs{};
  std::array<bool, kLutCount> rebuilt{};
  std::array<const gl::Program*, kLutCount> scans{};  // a 3D LUT's second draw
  const gl::Program* volume_above = nullptr;          // the volume's rows above the hills, without shaft taps
  int volume_above_row = 0;
  for (std::size_t k = 0; k < kLutCount; ++k) {
    const PassSpec& pass = LutPass(k);
    LutKey& key = keys[k];
    key.atmosphere = scene.atmosphere;
    key.defines = defines;
    for (const std::string& ignored : pass.ignores) key.defines.erase(ignored);
    if (pass.runs_when != RunsWhen::kAtmosphereChanges) {
      key.view = ViewFrame::Of(params, pass.runs_when == RunsWhen::kViewOrOrientationChanges);
      key.view_samples = params.samples.x;
    }
    if (pass.name == std::string_view(kSkyViewPass) && sky_half_only) key.rows = extents[k].y / 2;
    // The sky irradiance LUT's rows up to the terrain's highest point (the ground's row without terrain):
    // no lookup reads higher (core::SkyIrradianceRowsRead); the rows above keep the pass's clear, 0.
    if (pass.name == std::string_view(kSkyIrradiancePass) && !overrides_.every_irradiance_row) {
      const double highest_km = terrain ? scene.terrain.max_height_km : 0.0;
      const int read =
          core::SkyIrradianceRowsRead(highest_km, scene.atmosphere.planet.atmosphere_height_km, extents[k].y);
      key.rows = read < extents[k].y ? read : 0;
      // Above the ground's row only the terrain reads it, at the cos sun zeniths of the surface in view:
      // those columns alone (core::SkyIrradianceColumnsRead); the first row, the ground's, is whole.
      const core::SkyIrradianceColumns columns = core::SkyIrradianceColumnsRead(
          glm::dvec3(params.camera_from_center_km), glm::dvec3(params.sun_direction),
          scene.atmosphere.planet.radius_km, highest_km, extents[k].x);
      if (columns.count < extents[k].x) {
        key.column_first = columns.first;
        key.column_count = columns.count;
      }
    }
    // The volume's froxel rows whose rays stay above the hills' top (VolumeFirstRowAboveHills) hold no
    // terrain pixel and cross no light shaft: of them only the first two are drawn (the composite's bilinear
    // reads reach one row above a terrain pixel's), without the shadow taps (their results are discarded
    // above the top), and the rows above are left at 0 (all the sky pass reads there, the shafts' loss, is 0).
    if (pass.name == std::string_view(kAerialPerspectivePass) && !overrides_.whole_volume) {
      volume_above_row = VolumeFirstRowAboveHills(scene, params, extents[k].y);
      if (volume_above_row + 2 < extents[k].y) key.rows = volume_above_row + 2;
    }
    // A pass runs when its scene needs it and what it was built for differs, or a LUT it reads was
    // rebuilt this frame.
    bool stale = luts_[k].built_for != key;
    // A pass that reads the terrain's shadow map (the volume's light shafts) after the map was redrawn.
    const bool reads_shadow =
        std::find(pass.reads.begin(), pass.reads.end(), "terrain_shadow_map") != pass.reads.end();
    if (reads_shadow && shadow_changed && key.defines.count("TERRAIN_SHAFTS") != 0) stale = true;
    for (std::size_t earlier = 0; earlier < k; ++earlier) {
      for (const std::string& output : LutPass(earlier).writes) {
        const bool reads = std::find(pass.reads.begin(), pass.reads.end(), output) != pass.reads.end();
        if (reads && rebuilt[earlier]) stale = true;
      }
    }
    rebuilt[k] = needed[k] && stale;
    if (rebuilt[k]) programs[k] = &programs_.Get(LutPassKey(pass.fragment, key.defines));
    if (rebuilt[k] && extents[k].z > 1 && key.rows > 0 && key.defines.count("TERRAIN_SHAFTS") != 0) {
      gl::Defines no_taps = key.defines;
      no_taps.erase("TERRAIN_SHAFTS");
      volume_above = &programs_.Get(LutPassKey(pass.fragment, no_taps));
    }
    if (rebuilt[k] && extents[k].z > 1) scans[k] = &programs_.Get(LutPassKey(kAerialScanFragment, key.defines));
  }
  constexpr std::size_t kMs = 1;
  constexpr std::size_t kIrradiance = 2;
  // The interreflection's rounds of the multiple-scattering LUT: its ground's sky light alone
  // (GROUND_UPDATE).
  const gl::Program* ground_update = nullptr;
  if (programs[kMs] != nullptr && programs[kIrradiance] != nullptr && overrides_.ground_bounce_rounds > 0) {
    gl::Defines update_defines = keys[kMs].defines;
    update_defines["GROUND_UPDATE"] = "";
    ground_update = &programs_.Get(LutPassKey(LutPass(kMs).fragment, update_defines));
  }
  EnsureLutTargets();
  const auto draw = [&](std::size_t k, int rows) {
    const bool volume = LutPass(k).name == std::string_view(kAerialPerspectivePass);
    DrawLutPass(*programs[k], LutPass(k).name, luts_[k], extents[k].x, extents[k].y, extents[k].z, rows,
                scans[k], volume ? volume_above : nullptr, volume_above_row, keys[k].column_first,
                keys[k].column_count);
  };
  for (std::size_t k = 0; k < kLutCount; ++k) {
    if (programs[k] == nullptr) {
      report_.skipped.emplace_back(LutPass(k).name);
      continue;
    }
    // The first multiple-scattering round sees a ground lit by the sun alone.
    if (k == kMs && programs[kIrradiance] != nullptr) ClearLut(luts_[kIrradiance]);
    // Ground-air interreflection (docs/conventions.md, "Light on the ground"): each round builds the sky
    // irradiance on the ground, the first row (altitude 0: all the multiple-scattering pass reads), then
    // the multiple-scattering LUT again with its ground lit by it (only the ground's sky light summed anew:
    // the rest of the sum is the full pass's); the last irradiance pass fills every row.
    if (k == kIrradiance && ground_update != nullptr) {
      for (int round = 0; round < overrides_.ground_bounce_rounds; ++round) {
        draw(kIrradiance, 1);
        DrawLutPass(overrides_.full_ground_rounds ? *programs[kMs] : *ground_update, LutPass(kMs).name,
                    luts_[kMs], extents[kMs].x, extents[kMs].y, 1);
      }
    }
    draw(k, keys[k].rows);
    luts_[k].built_for = keys[k];
  }
}

void SkyRenderer::ClearLut(LutTarget& lut) {
  // The framebuffer's attachments: a 2D LUT's textures, a 3D LUT's atlas (its volume is only ever read
  // after a draw has filled the atlas and copied it), the atlas of a 2D LUT drawn in blocks (then copied).
  lut.framebuffer.Bind();
  const GLfloat zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  for (std::size_t output = 0; output < lut.textures.size(); ++output) {
    glClearBufferfv(GL_COLOR, static_cast<GLint>(output), zero);
  }
  if (lut.blocks && !lut.textures.empty()) {
    CopyLutBlocks(lut.framebuffer.id(), lut.textures,
                  LutBlocks(lut.textures[0].width(), lut.textures[0].height()));
  }
  gl::Framebuffer::BindDefault();
}

SkyRenderer::ViewFrame SkyRenderer::ViewFrame::Of(const SkyParams& params, bool orientation) {
  ViewFrame frame;
  frame.camera_from_center_km = params.camera_from_center_km;
  frame.sun_direction = params.sun_direction;
  if (orientation) {
    frame.camera_forward = params.camera_forward;
    frame.camera_right = params.camera_right;
    frame.camera_up = params.camera_up;
  }
  return frame;
}

void SkyRenderer::UpdateScreenCones(const core::Scene& scene, const SkyParams& params, int width, int height,
                                    ScreenConesKey::Wanted wanted) {
  const ScreenConesKey key{wanted, ViewFrame::Of(params), scene.atmosphere.planet.radius_km,
                           scene.sun.angular_radius_deg, width, height};
  if (screen_cones_.key == key) return;
  screen_cones_ = {key, 0, 0, 0, 0};
  if (!wanted.sky_regions && !wanted.far_mask) return;
  std::vector<glm::vec3> directions;
  if (wanted.sky_regions) {
    directions = SkyRegionDirections(scene, params, width, height, wanted.sun_disk,
                                     &screen_cones_.ground_inner_vertices, &screen_cones_.ground_vertices);
  }
  screen_cones_.region_vertices = directions.size();
  if (wanted.far_mask) {
    // Triangles of the volume's sphere over the view (vertices at its radius, so they lie inside it): every
    // pixel whose terrain is beyond the sphere is behind a triangle, and a few just nearer, which the
    // composite's march serves as well.
    const glm::dvec3 forward(params.camera_forward);
    const double corner =
        std::atan(std::sqrt(glm::dot(glm::dvec3(params.camera_right), glm::dvec3(params.camera_right)) +
                            glm::dot(glm::dvec3(params.camera_up), glm::dvec3(params.camera_up))));
    for (const glm::dvec3& direction : core::ConeTriangles(forward, std::min(corner + 0.05, core::kPi), 32)) {
      directions.push_back(glm::vec3(direction * kAerialPerspectiveDepthKm));
    }
    screen_cones_.far_mask_vertices = directions.size() - screen_cones_.region_vertices;
  }
  sky_regions_array_.Bind();
  sky_regions_.Bind(GL_ARRAY_BUFFER);
  sky_regions_.SetData(std::as_bytes(std::span<const glm::vec3>(directions)), GL_STREAM_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
  glBindVertexArray(0);
}

void SkyRenderer::Render(const core::Scene& scene, int width, int height, Projection projection) {
  if (std::string error = CheckRenderSize(width, height); !error.empty()) throw std::invalid_argument(error);
  EnsureTargets(width, height);
  const SkyParams params = MakeSkyParams(scene, width, height, projection);
  params_.Update(params);
  const bool terrain = scene.terrain.enabled && projection == Projection::kPerspective;
  const bool lut = scene.render.method == core::Method::kLut;
  const bool reversed_z = terrain && !overrides_.log_depth && gl::HasClipControl();
  info_ = {scene.render.method,        width,   height,    projection, params.samples.x,
           lut ? 0 : params.samples.y, terrain, reversed_z};
  report_ = {};
  // The terrain's shadow map: fitted around the camera when the terrain is drawn and can be seen shadowed.
  shadow_frame_.reset();
  if (terrain && (scene.render.terrain_shadows || scene.render.light_shafts)) {
    shadow_frame_ = core::FitTerrainShadow(scene.terrain, scene.atmosphere.planet.radius_km, RenderedCameraKm(scene),
                                           core::DirectionFromAngles(scene.sun.elevation_deg, scene.sun.azimuth_deg));
  }
  const bool surface_shadow = shadow_frame_ && scene.render.terrain_shadows;
  const bool shafts = shadow_frame_ && scene.render.light_shafts;
  info_.terrain_shadow = shadow_frame_.has_value();
  info_.light_shafts = shafts;

  // Variants. The sky-view LUT serves a camera inside the atmosphere below the switch altitude.
  gl::Defines defines = SceneDefines(scene, overrides_);
  if (shafts) defines["TERRAIN_SHAFTS"] = "";
  const double altitude = params.planet.w;
  const bool sky_view = lut && !overrides_.direct_sky_march &&
                        altitude < kSkyViewMaxAltitudeFraction * scene.atmosphere.planet.atmosphere_height_km;
  const bool sun_disk = overrides_.full_variants || (params.samples.w != 0 && !PlanetHidesSun(scene, params));

  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_CULL_FACE);
  // Programs and the mesh first: compiling a variant and building the mesh are CPU work that the GPU
  // timers should not straddle (UpdateLuts gets its programs before its first timer too).
  const gl::ProgramKey sky_key = SkyProgramKey(defines, lut, sky_view, sun_disk);
  // The sky pass in regions (core/sky_regions.h) for a perspective image: the whole program over the
  // ground's cone, the sun's over its cone, the open sky's elsewhere; one whole pass for equirect.
  const bool sky_regions = projection == Projection::kPerspective && !overrides_.whole_sky_pass;
  // The ground the terrain leaves: where the terrain is drawn it covers the ground's cone (the terrain reaches
  // the horizon), so the sky-view LUT holds only its sky half and the ground region marches its few pixels
  // that the terrain does not cover, those whose ray hits the sphere (the mask's), instead of reading them.
  const bool ground_marched = sky_view && sky_regions && terrain;
  const gl::Program& sky = programs_.Get(
      sky_regions ? SkyProgramKey(defines, lut, sky_view && !ground_marched, sun_disk, SkyRegion::kGround) : sky_key);
  const gl::Program* ground_mask = ground_marched ? &programs_.Get(SkyGroundMaskKey(defines)) : nullptr;
  const gl::Program* sky_sun =
      sky_regions && sun_disk ? &programs_.Get(SkyProgramKey(defines, lut, sky_view, true, SkyRegion::kSun)) : nullptr;
  const gl::Program* sky_open =
      sky_regions ? &programs_.Get(SkyProgramKey(defines, lut, sky_view, false, SkyRegion::kOpenSky)) : nullptr;
  // The LUT method's composite marks the terrain's pixels beyond the volume's depth by drawing the sphere
  // of that radius around the camera with the depth test (UpdateScreenCones).
  const bool far_mask = terrain && lut;
  UpdateScreenCones(scene, params, width, height, {sky_regions, sun_disk, far_mask});
  const std::size_t ground_inner_vertices = screen_cones_.ground_inner_vertices;
  const std::size_t ground_vertices = screen_cones_.ground_vertices;
  const std::size_t region_vertices = screen_cones_.region_vertices;
  const std::size_t far_mask_vertices = screen_cones_.far_mask_vertices;
  const gl::Program& tonemap = programs_.Get(TonemapProgramKey(scene.render.tonemap, display_options_.view));
  const bool auto_exposure = scene.camera.exposure_mode == core::ExposureMode::kAuto;
  const gl::Program* exposure_program =
      auto_exposure || display_options_.measure ? &programs_.Get(ExposureProgramKey()) : nullptr;
  const gl::Program* terrain_program = nullptr;
  // The silhouette filter: only where terrain is drawn, on the rows where its silhouette can meet the sky.
  const RowBand silhouette_rows = !terrain || !scene.render.antialias ? RowBand{}
                                  : overrides_.antialias_every_row    ? RowBand{0, height - 1}
                                                                      : SilhouetteRows(scene, params, height);
  const gl::Program* antialias = silhouette_rows.empty() ? nullptr : &programs_.Get(AntialiasProgramKey());
  // The composite's programs: the march (every pixel with the raymarch; with the LUT method those beyond
  // the volume), and with the LUT method the volume (the terrain's program draws the mask between them).
  const gl::Program* composite_march = nullptr;
  const gl::Program* composite_volume = nullptr;
  std::optional<gl::ProgramKey> terrain_key;
  core::TerrainView terrain_view;
  if (terrain) {
    terrain_key = TerrainProgramKey(defines, lut, reversed_z, surface_shadow);
    terrain_program = &programs_.Get(*terrain_key);
    composite_march = &programs_.Get(AerialCompositeProgramKey(defines, lut, CompositeDraw::kMarch, surface_shadow));
    if (lut) {
      composite_volume =
          &programs_.Get(AerialCompositeProgramKey(defines, lut, CompositeDraw::kVolume, surface_shadow));
    }
    // CPU work; timed only by the wall clock (bench --pass-wall), where it is a pass's share of a frame.
    const bool time_mesh = timer_.clock() == gl::GpuTimer::Clock::kWallBetweenFinishes;
    if (time_mesh) timer_.Begin("terrain_mesh");
    terrain_view = TerrainViewOf(scene, params, !overrides_.no_terrain_culling, shadow_frame_);
    terrain_mesh_.Update(scene.terrain, scene.atmosphere.planet.radius_km, terrain_view);
    if (time_mesh) {
      timer_.End();
      report_.ran.emplace_back("terrain_mesh");  // so that the bench counts its time in this frame
    }
  }
  const gl::Program* shadow_program = shadow_frame_ ? &programs_.Get(TerrainShadowProgramKey()) : nullptr;
  report_.variant_key =
      std::string(MethodName(scene.render.method)) + " sky[" + DefinesText(sky_key.defines) + "]";
  if (terrain_key) report_.variant_key += " terrain[" + DefinesText(terrain_key->defines) + "]";

  // Clearing before the first timer starts also gives Mesa's llvmpipe a scene to date the query
  // from: its first GL_TIME_ELAPSED query of a context otherwise counts from time 0 (boot).
  hdr_target_.Bind();
  glViewport(0, 0, width, height);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  // The HDR image is not cleared: the composite (stencil 1 and 3) and the sky pass (stencil 0) write every
  // pixel. The terrain's normal is read only where its distance is written (stencil 1).
  if (terrain) {
    // The terrain's distance 0 where it covers nothing.
    terrain_target_.Bind();
    glDepthMask(GL_TRUE);
    glStencilMask(0xFF);
    glClearDepth(reversed_z ? 0.0 : 1.0);
    glClearStencil(0);
    const GLfloat no_terrain[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    glClearBufferfv(GL_COLOR, 0, no_terrain);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  } else {
    // The sky's regions mark the pixels they drew in the stencil (depth too: one write of the packed buffer).
    glDepthMask(GL_TRUE);
    glStencilMask(0xFF);
    glClearStencil(0);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  }

  // The raymarch builds the sky irradiance LUT too, from the transmittance LUT: the LUT passes' variant
  // has TRANSMITTANCE_LUT instead of LIGHT_MARCH. (A light march inside every direction of every texel
  // would also exceed llvmpipe's bound on a loop's iterations per invocation, 65535, at 64 light samples.)
  gl::Defines lut_defines = defines;
  if (!lut) {
    lut_defines.erase("LIGHT_MARCH");
    lut_defines["TRANSMITTANCE_LUT"] = "";
  }
  // The shadow map first (the aerial-perspective volume's shafts read it): the cascades whose light, view
  // orientation or terrain changed, or from whose drawing the camera has moved too far; the others keep
  // their maps, their mapping moved with the camera (MakeShadowParams).
  bool shadow_changed = false;
  std::array<bool, core::kShadowCascades> redraw{};
  const glm::dvec3 camera_km = RenderedCameraKm(scene);
  if (shadow_frame_) {
    for (std::size_t c = 0; c < redraw.size(); ++c) {
      const core::ShadowCascade& cascade = shadow_frame_->cascades[c];
      const TerrainShadowKey key{scene.terrain,
                                 scene.atmosphere.planet.radius_km,
                                 shadow_frame_->sun,
                                 shadow_frame_->depth_half_km,
                                 shadow_frame_->shadow_length_km,
                                 cascade.radius_km,
                                 terrain_view.forward,
                                 terrain_view.right,
                                 terrain_view.up,
                                 overrides_.no_terrain_culling};
      const double travel = glm::length(camera_km - shadow_maps_[c].origin_km);
      redraw[c] = shadow_keys_[c] != key || travel > core::kShadowTravelTexels * shadow_maps_[c].cascade.texel_km();
      if (!redraw[c]) continue;
      shadow_keys_[c] = key;
      shadow_maps_[c] = {cascade, camera_km};
      shadow_changed = true;
    }
  }
  shadow_params_.Update(MakeShadowParams(shadow_frame_, shadow_maps_, camera_km, scene.terrain.max_height_km));
  if (shadow_changed) {
    DrawTerrainShadow(*shadow_program, *shadow_frame_, camera_km, redraw);
  } else {
    report_.skipped.emplace_back(kTerrainShadowPass);
  }
  UpdateLuts(scene, params, lut_defines, sky_view, ground_marched, terrain, shadow_changed);

  glViewport(0, 0, width, height);
  if (terrain) {
    {
      const auto scope = timer_.Measure(kTerrainPass);
      terrain_target_.Bind();
      // Nearest surface wins; every covered pixel gets stencil 1. Reversed-Z: depth near / w in (0, 1],
      // larger is nearer; the log-depth fallback writes gl_FragDepth, smaller is nearer.
      if (reversed_z) glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
      glEnable(GL_DEPTH_TEST);
      glDepthFunc(reversed_z ? GL_GREATER : GL_LESS);
      glEnable(GL_STENCIL_TEST);
      glStencilFunc(GL_ALWAYS, 1, 0xFF);
      glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
      // Only the faces turned toward the camera (counter-clockwise on screen: the mesh winds each face
      // counter-clockwise seen from the side its normal points to). A camera above a heightfield sees a
      // back face only through a front face nearer it, so culling changes no pixel; llvmpipe then sets up
      // and bins only those triangles.
      glEnable(GL_CULL_FACE);
      glCullFace(GL_BACK);
      terrain_program->Use();
      gl::BindUniformBlock(*terrain_program, "SkyParams", kSkyParamsBinding, params_);
      BindSamplers(*terrain_program, kTerrainPass);
      // Nearest first (early depth rejects what a nearer hill hides); with terrain shadows the mesh holds
      // their casters out of view too: only the groups in view.
      const bool in_view_only = shadow_frame_ && terrain_view.cull;
      info_.terrain_triangles = terrain_mesh_.DrawGroupsNearestFirst([&](const core::TerrainMesh::Group& group) {
        return !in_view_only || !core::TerrainBoxOutsideFrustum(terrain_view, group.lo, group.hi);
      });
      glDisable(GL_CULL_FACE);
      glDisable(GL_DEPTH_TEST);
      if (reversed_z) glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
      report_.ran.emplace_back(kTerrainPass);
    }
    {
      // The lit surface and the air in front of it, once per covered pixel: inscatter + transmittance x
      // surface, from the terrain's distance and normal (deferred: a software rasterizer shades each 4 x 4
      // block a small triangle touches whole, so lighting in the terrain pass cost several times the
      // pixels it covered, docs/performance.md). The LUT method first marks the pixels beyond the volume
      // (stencil 1 -> 3) where the volume's sphere is nearer than the terrain (the terrain's program on
      // the sphere's triangles, depth test on, no colour or depth written: early tests only; a discarding
      // full-screen mask cost a tenth of the frame), then reads the volume on stencil 1 and marches
      // stencil 3: each program runs only on its own pixels (a software rasterizer would otherwise run the
      // march's code on every pixel).
      const auto scope = timer_.Measure(kAerialCompositePass);
      hdr_target_.Bind();
      const auto draw = [&](const gl::Program& program, GLint stencil, GLuint stencil_mask) {
        glStencilFunc(GL_EQUAL, stencil, stencil_mask);
        program.Use();
        gl::BindUniformBlock(program, "SkyParams", kSkyParamsBinding, params_);
        gl::BindUniformBlock(program, "ShadowParams", kShadowParamsBinding, shadow_params_);
        BindSamplers(program, kAerialCompositePass);
        SetTerrainAlbedoUniforms(program, scene.terrain);
        gl::DrawFullscreenTriangle(empty_);
      };
      constexpr GLint kFar = 3;
      // Only the rows where terrain can lie beyond the volume (FarTerrainRows): the mask and the march are
      // scissored to them, and left out where there are none.
      const RowBand far_rows = !far_mask                      ? RowBand{}
                               : overrides_.every_row          ? RowBand{0, height - 1}
                                                               : FarTerrainRows(scene, params, height,
                                                                                kAerialPerspectiveDepthKm);
      if (!far_rows.empty()) {
        glEnable(GL_SCISSOR_TEST);
        glScissor(0, far_rows.lo, width, far_rows.hi - far_rows.lo + 1);
        if (reversed_z) glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(reversed_z ? GL_GREATER : GL_LESS);
        glDepthMask(GL_FALSE);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glStencilFunc(GL_EQUAL, kFar, 0x01);  // the terrain's pixels (bit 1); 3 where the sphere is nearer
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
        terrain_program->Use();
        gl::BindUniformBlock(*terrain_program, "SkyParams", kSkyParamsBinding, params_);
        sky_regions_array_.Bind();
        glDrawArrays(GL_TRIANGLES, static_cast<GLint>(region_vertices), static_cast<GLsizei>(far_mask_vertices));
        glBindVertexArray(0);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthMask(GL_TRUE);
        glDisable(GL_DEPTH_TEST);
        if (reversed_z) glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
        glDisable(GL_SCISSOR_TEST);
      }
      glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
      if (composite_volume != nullptr) {
        // Only the rows where terrain can lie (TerrainRows): the rest of the full-screen draw would only fail
        // the stencil test.
        const RowBand rows = overrides_.every_row ? RowBand{0, height - 1} : TerrainRows(scene, params, height);
        if (!rows.empty()) {
          glEnable(GL_SCISSOR_TEST);
          glScissor(0, rows.lo, width, rows.hi - rows.lo + 1);
          draw(*composite_volume, 1, 0xFF);
          glDisable(GL_SCISSOR_TEST);
        }
        if (!far_rows.empty()) {
          glEnable(GL_SCISSOR_TEST);
          draw(*composite_march, kFar, 0xFF);
          glDisable(GL_SCISSOR_TEST);
        }
      } else {
        draw(*composite_march, 1, 0xFF);
      }
      report_.ran.emplace_back(kAerialCompositePass);
    }
    // The sky pass then draws only where stencil is still 0: it never overwrites terrain.
    glStencilFunc(GL_EQUAL, 0, 0xFF);
  } else {
    report_.skipped.emplace_back(kTerrainPass);
    report_.skipped.emplace_back(kAerialCompositePass);
  }
  hdr_target_.Bind();
  {
    const auto scope = timer_.Measure(kSkyPass);
    const double sun_radius = core::Radians(scene.sun.angular_radius_deg);
    const double half_sin = std::sin(0.5 * sun_radius);
    const auto use = [&](const gl::Program& program) {
      program.Use();
      gl::BindUniformBlock(program, "SkyParams", kSkyParamsBinding, params_);
      gl::BindUniformBlock(program, "ShadowParams", kShadowParamsBinding, shadow_params_);
      program.SetVec4("sun_disk", static_cast<float>(sun_radius), static_cast<float>(half_sin * half_sin), 0.0f, 0.0f);
      BindSamplers(program, kSkyPass);
    };
    if (sky_regions) {
      // Each region draws only where the stencil is still 0 (no terrain, no region before it) and sets its
      // bit 2: the ground's cone first, then the sun's, then the open sky over the rest.
      glEnable(GL_STENCIL_TEST);
      glStencilFunc(GL_EQUAL, 0, 0xFF);
      glStencilMask(0x02);
      glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
      sky_regions_array_.Bind();
      if (ground_mask != nullptr) {
        // The ground's march over the cone's core (every ray there hits the sphere); over its band only where
        // the mask finds that the ray does (bit 3; a discarding program has its stencil test after it runs,
        // so it is drawn on the band alone), the rest of the band left to the open sky's program.
        const auto band_first = static_cast<GLint>(ground_inner_vertices);
        const auto band_count = static_cast<GLsizei>(ground_vertices - ground_inner_vertices);
        use(sky);
        glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(ground_inner_vertices));
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glStencilMask(0x04);
        ground_mask->Use();
        gl::BindUniformBlock(*ground_mask, "SkyParams", kSkyParamsBinding, params_);
        glDrawArrays(GL_TRIANGLES, band_first, band_count);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glStencilFunc(GL_EQUAL, 0x04, 0xFF);
        glStencilMask(0x02);
        use(sky);
        glDrawArrays(GL_TRIANGLES, band_first, band_count);
        glStencilFunc(GL_EQUAL, 0, 0xFF);
      } else {
        use(sky);
        glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(ground_vertices));
      }
      if (sky_sun != nullptr) {
        use(*sky_sun);
        glDrawArrays(GL_TRIANGLES, static_cast<GLint>(ground_vertices),
                     static_cast<GLsizei>(region_vertices - ground_vertices));
      }
      glBindVertexArray(0);
      glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
      glStencilMask(0xFF);
      // The open sky only on the rows where sky can lie (SkyRows: above the sphere's horizon).
      const RowBand rows = overrides_.every_row ? RowBand{0, height - 1} : SkyRows(scene, params, height);
      if (!rows.empty()) {
        use(*sky_open);
        glEnable(GL_SCISSOR_TEST);
        glScissor(0, rows.lo, width, rows.hi - rows.lo + 1);
        gl::DrawFullscreenTriangle(empty_);
        glDisable(GL_SCISSOR_TEST);
      }
    } else {
      use(sky);
      gl::DrawFullscreenTriangle(empty_);
    }
    report_.ran.emplace_back(kSkyPass);
  }
  glDisable(GL_STENCIL_TEST);
  if (antialias != nullptr) {
    // The silhouette pixels mixed with their neighbour across the edge (antialias.frag.glsl), read from a
    // copy of the image; the pass discards every other pixel, which keeps its value. Both the copy and the
    // draw cover only the rows where the silhouette can lie (its neighbours across the edge included); the
    // copy one row more each side, so that a pixel drawn never reads a row the copy left out.
    const auto scope = timer_.Measure(kAntialiasPass);
    const int rows = silhouette_rows.hi - silhouette_rows.lo + 1;
    const int copy_lo = std::max(silhouette_rows.lo - 1, 0);
    const int copy_end = std::min(silhouette_rows.hi + 2, height);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, hdr_target_.id());
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, hdr_unfiltered_target_.id());
    glBlitFramebuffer(0, copy_lo, width, copy_end, 0, copy_lo, width, copy_end, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    hdr_target_.Bind();
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, silhouette_rows.lo, width, rows);
    antialias->Use();
    BindSamplers(*antialias, kAntialiasPass);
    gl::DrawFullscreenTriangle(empty_);
    glDisable(GL_SCISSOR_TEST);
    report_.ran.emplace_back(kAntialiasPass);
  } else {
    report_.skipped.emplace_back(kAntialiasPass);
  }
  exposure_ = {};
  exposure_.mode = scene.camera.exposure_mode;
  if (exposure_program != nullptr) {
    MeasureExposure(*exposure_program);
  } else {
    report_.skipped.emplace_back(kExposurePass);
  }
  if (auto_exposure) {
    exposure_.target_ev =
        core::AutoExposureEv(exposure_.mean_log2_luminance, scene.camera.exposure_compensation_ev);
    exposure_.ev =
        display_options_.adapt_dt_s && adapted_ev_
            ? core::AdaptExposureEv(*adapted_ev_, exposure_.target_ev, scene.camera.adaptation_speed_per_s,
                                    *display_options_.adapt_dt_s)
            : exposure_.target_ev;
    adapted_ev_ = exposure_.ev;
  } else {
    exposure_.ev = exposure_.target_ev = scene.camera.exposure_ev;
    adapted_ev_.reset();
  }
  glViewport(0, 0, width, height);
  {
    const auto scope = timer_.Measure(kTonemapPass);
    display_target_.Bind();
    tonemap.Use();
    BindSamplers(tonemap, kTonemapPass);
    tonemap.SetFloat("exposure_scale", static_cast<float>(std::exp2(exposure_.ev)));
    gl::DrawFullscreenTriangle(empty_);
    report_.ran.emplace_back(kTonemapPass);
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
  terrain_target_.Bind();
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  std::vector<float> written(distance.size());
  glReadPixels(0, 0, width, height, GL_RED, GL_FLOAT, written.data());
  gl::Framebuffer::BindDefault();
  glPixelStorei(GL_PACK_ALIGNMENT, alignment);
  gl::CheckErrors("SkyRenderer::ReadTerrainDistanceKm");
  for (std::size_t i = 0; i < written.size(); ++i) {
    if (written[i] > 0.0f) distance[i] = written[i];
  }
  gl::FlipRows(distance, static_cast<std::size_t>(width), height);
  return distance;
}

void SkyRenderer::BlitDisplayToDefault(int x, int y, int width, int height) const {
  if (!display_) return;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, display_target_.id());
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, display_.width(), display_.height(), x, y, x + width, y + height,
                    GL_COLOR_BUFFER_BIT, GL_LINEAR);
  gl::Framebuffer::BindDefault();
  gl::CheckErrors("SkyRenderer::BlitDisplayToDefault");
}

std::vector<float> SkyRenderer::ReadLinearRgba() const {
  if (!hdr_) return {};
  std::vector<float> pixels = gl::ReadPixelsRgba(hdr_target_, 0, 0, 0, hdr_.width(), hdr_.height());
  gl::FlipRows(pixels, static_cast<std::size_t>(hdr_.width()) * 4, hdr_.height());
  return pixels;
}

std::vector<float> SkyRenderer::ReadLut(std::string_view sampler, int* width, int* height) const {
  for (std::size_t k = 0; k < kLutCount; ++k) {
    const std::vector<std::string>& writes = LutPass(k).writes;
    for (std::size_t output = 0; output < writes.size() && output < luts_[k].textures.size(); ++output) {
      const gl::Texture& texture = luts_[k].textures[output];
      if (writes[output] != sampler || texture.depth() != 1) continue;
      *width = texture.width();
      *height = texture.height();
      return gl::ReadTextureRgba(texture);
    }
  }
  *width = 0;
  *height = 0;
  return {};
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
  gl::FlipRows(pixels, static_cast<std::size_t>(width) * 4, height);
  return pixels;
}

}  // namespace sky::render
