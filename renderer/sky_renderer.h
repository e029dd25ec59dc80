// SkyRenderer: draws a scene's terrain (lit surface, then the air in front of it in one full-screen pass)
// and its sky (with the shaded planet ground) by raymarched single scattering or by Hillaire 2020's LUT
// pipeline into an RGBA32F HDR target (linear radiance), then tone-maps it into an RGBA8 display target.
// Needs a current GL 3.3 core context.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "renderer/core/exposure.h"
#include "renderer/core/scene.h"
#include "renderer/core/sky_irradiance.h"
#include "renderer/core/terrain_shadow.h"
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
  core::Method method = core::Method::kRaymarch;
  int width = 0;
  int height = 0;
  Projection projection = Projection::kPerspective;
  int view_samples = 0;
  int light_samples = 0;  // 0: light march off (raymarch: sun path treated as unattenuated) or lut
  bool terrain = false;   // the terrain pass ran (terrain.enabled and a perspective projection)
  bool reversed_z = false;  // the terrain's depth: reversed-Z float (clip control), else log depth
  std::size_t terrain_triangles = 0;  // drawn: the level-of-detail nodes in view (TerrainMeshBuffers::Draw)
  bool terrain_shadow = false;  // the terrain's shadow map was in use (render.terrain_shadows or light_shafts)
  bool light_shafts = false;    // the air was shadowed by it too
};

const char* ProjectionName(Projection projection);
const char* MethodName(core::Method method);  // "raymarch", "lut"

// The passes a Render may run, in order, by the names the timers and reports use (the pass table in
// renderer/sky_renderer.cpp describes each: shader, inputs, outputs, what makes it run).
inline constexpr const char* kTerrainShadowPass = "terrain_shadow";  // the sun's depth map of the terrain
inline constexpr const char* kTransmittancePass = "transmittance_lut";
inline constexpr const char* kMultipleScatteringPass = "multiple_scattering_lut";
inline constexpr const char* kSkyIrradiancePass = "sky_irradiance_lut";  // the sky's light on the ground
inline constexpr const char* kSkyViewPass = "sky_view_lut";
inline constexpr const char* kAerialPerspectivePass = "aerial_perspective";
inline constexpr const char* kTerrainPass = "terrain";
inline constexpr const char* kAerialCompositePass = "aerial_composite";  // the air in front of the terrain
inline constexpr const char* kSkyPass = "sky";
inline constexpr const char* kAntialiasPass = "antialias";  // the terrain's silhouette against the sky
inline constexpr const char* kExposurePass = "exposure";  // auto exposure: the HDR image's log2 luminance
inline constexpr const char* kTonemapPass = "tonemap";

// LUT sizes (texels): Hillaire 2020 section 5 (transmittance as Bruneton 2017, RGBA32F: "16F gives
// artifacts").
inline constexpr int kTransmittanceLutWidth = 256;  // x_mu
inline constexpr int kTransmittanceLutHeight = 64;  // x_r
inline constexpr int kMultipleScatteringLutSize = 32;
// The sky irradiance LUT: cos sun zenith x altitude, the nodes of core::SkyIrradianceTable.
inline constexpr int kSkyIrradianceLutWidth = core::kSkyIrradianceColumns;
inline constexpr int kSkyIrradianceLutHeight = core::kSkyIrradianceRows;
inline constexpr int kSkyViewLutWidth = 192;       // longitude from the sun's side
inline constexpr int kSkyViewLutHeight = 108;      // latitude, split at the horizon
inline constexpr int kAerialPerspectiveSize = 32;  // froxels per axis

// The LUT method samples the sky-view LUT while the camera's altitude is below this fraction of the
// atmosphere's height; above it (and outside the atmosphere) each sky pixel marches its view ray with
// the transmittance and multiple-scattering LUTs. Higher up the bright limb shrinks to a band a few
// degrees wide above the horizon, which the 54 rows above the horizon resolve ever worse: measured on the
// default Earth (64 x 32 equirect, sun 1 and 10 degrees), the LUT differs from the direct march by a 95th
// percentile of <= 0.46 % (max 0.9 %) up to 30 km, 1.1 % at 40 km, 1.5 % at 80 km and 6.7 % at 99 km.
inline constexpr double kSkyViewMaxAltitudeFraction = 0.3;

// Ground-air interreflection: after the multiple-scattering LUT (its ground lit by the sun), this many
// rounds of the sky irradiance on the ground (its first row) and the multiple-scattering LUT again with its
// ground lit by it as well, before the full sky irradiance LUT (docs/conventions.md, "Light on the ground").
inline constexpr int kGroundBounceRounds = 2;

// What the last Render ran: every pass of the list above either ran or was skipped (not needed by the
// method or the scene, or its inputs did not change), and the shader variants of the drawn passes.
struct FrameReport {
  std::vector<std::string> ran;
  std::vector<std::string> skipped;
  std::string variant_key;  // "lut sky[DEFINES...] terrain[DEFINES...]"
};

// The LUTs' resolutions: the defaults above (Hillaire 2020's), or reduced and raised ones for the
// error-against-time report. The shaders read each LUT's size from the texture.
struct LutSizes {
  int transmittance_width = kTransmittanceLutWidth;
  int transmittance_height = kTransmittanceLutHeight;
  int multiple_scattering = kMultipleScatteringLutSize;
  int sky_irradiance_width = kSkyIrradianceLutWidth;
  int sky_irradiance_height = kSkyIrradianceLutHeight;
  int sky_view_width = kSkyViewLutWidth;
  int sky_view_height = kSkyViewLutHeight;
  int aerial_perspective = kAerialPerspectiveSize;
  bool operator==(const LutSizes&) const = default;
  // Every size multiplied by `factor` (at least 4 texels per axis; the sky view's height stays even).
  LutSizes Scaled(double factor) const;
  int sky_view_height_half() const { return sky_view_height / 2; }
};

// The exposure pass's target: the HDR image in blocks of `block` x `block` pixels, at most
// kExposureTargetMax texels along the longer side.
inline constexpr int kExposureTargetMax = 128;

// The display image: the scene tone-mapped, or the clipping view (false colour: red where the display
// clips, blue more than kFalseColourDarkStops below middle grey, the display's luminance in grey elsewhere).
enum class ViewMode { kImage, kFalseColour };
inline constexpr double kFalseColourDarkStops = 6.0;

// How the editor shows frames; headless renders keep the defaults.
struct DisplayOptions {
  ViewMode view = ViewMode::kImage;
  bool measure = false;  // run the exposure pass with manual exposure too (the editor's histogram)
  // Auto exposure: move from the previous frame's exposure toward this frame's measurement over this
  // many seconds (Camera::adaptation_speed_per_s); nullopt (headless): use the measurement at once.
  std::optional<double> adapt_dt_s;
  bool operator==(const DisplayOptions&) const = default;
};

// The exposure the last Render used, and the measurement when the exposure pass ran.
struct ExposureInfo {
  core::ExposureMode mode = core::ExposureMode::kManual;
  double ev = 0.0;         // what the tone map used: exposure_ev (manual) or the adapted auto exposure
  double target_ev = 0.0;  // auto: the exposure of this frame's measurement (ev is there once adapted)
  bool measured = false;   // the exposure pass ran: the mean and histogram are this frame's
  double mean_log2_luminance = core::kHistogramMinLog2;  // trimmed mean (renderer/core/exposure.h)
  core::LuminanceHistogram histogram;
  // Auto exposure has reached its target (within 0.01 EV); always true for manual exposure.
  bool Settled() const { return mode == core::ExposureMode::kManual || std::abs(ev - target_ev) < 0.01; }
};

// Test hooks that override the renderer's choices.
struct RendererOverrides {
  bool full_variants = false;     // never prune: no NO_MIE / NO_OZONE, SUN_DISK always compiled in
  bool direct_sky_march = false;  // lut: march every sky pixel even where the sky-view LUT would serve
  bool log_depth = false;         // the terrain's log-depth fallback even where clip control is offered
  bool no_terrain_culling = false;  // select terrain nodes by distance alone, in view or not
  int ground_bounce_rounds = kGroundBounceRounds;  // interreflection rounds (measurements of 0, 1, 2, ...)
  bool full_ground_rounds = false;   // each round marches the multiple-scattering LUT anew, not GROUND_UPDATE
  bool antialias_every_row = false;  // the silhouette filter over the whole image, not SilhouetteRows' band
  bool whole_sky_pass = false;  // the sky pass's full program on every pixel, not split into its regions
  bool whole_volume = false;  // every froxel row of the volume drawn, and with the shafts' taps, above the hills too
  bool every_row = false;  // the composite's and the open sky's draws over every row, not their row bands
  bool every_irradiance_row = false;  // the sky irradiance LUT's every texel, not only those a lookup reads
};

// What a cascade of the terrain's shadow map was last drawn for, but the camera's position: the terrain, the
// light (core::FitTerrainShadow's frame: its axes, depth range and shadow length, the cascade's size) and
// the view's orientation (the mesh holds the casters whose shadows can fall into the view). A cascade is
// redrawn when this changes or the camera has moved core::kShadowTravelTexels of its texels.
struct TerrainShadowKey {
  core::Terrain terrain;
  double planet_radius_km = 0.0;
  glm::dvec3 sun{0.0};
  double depth_half_km = 0.0;
  double shadow_length_km = 0.0;
  double radius_km = 0.0;
  glm::dvec3 forward{0.0};
  glm::dvec3 right{0.0};
  glm::dvec3 up{0.0};
  bool no_culling = false;
  bool operator==(const TerrainShadowKey&) const = default;
};

class SkyRenderer {
 public:
  // Builds nothing yet: programs are compiled on first use, targets sized on the first Render.
  SkyRenderer();

  // Method "lut" first fills the LUTs it needs: transmittance and multiple scattering (this one only with
  // render.multiple_scattering) when the atmosphere changed, the sky-view LUT (camera inside the
  // atmosphere) and the aerial-perspective volume (terrain drawn) when the atmosphere, sun or camera
  // changed. Then the terrain pass ("terrain", when terrain.enabled and the projection is perspective:
  // the lit surface and its distance, nearest first by the depth test), the aerial-perspective composite
  // ("aerial_composite": the air in front of the terrain, once per covered pixel), the sky pass ("sky") on
  // the pixels the terrain left uncovered (stencil), the silhouette filter ("antialias", with terrain and
  // render.antialias: the terrain's edge against the sky mixed with its neighbours), the exposure pass
  // ("exposure", with auto exposure or DisplayOptions::measure: the image's luminance read back, exposure())
  // and the tone-map pass ("tonemap", at exposure().ev, in the display's ViewMode), each timed. The
  // targets are re-created only when the size changes, the terrain's level-of-detail mesh only when the
  // camera, the terrain or the planet radius change. Equirect images draw no terrain (its triangles would
  // need splitting at the seam and poles), only the planet's ground. Throws std::invalid_argument, before any
  // GL allocation, for a size that CheckRenderSize (renderer/render_size.h) refuses.
  void Render(const core::Scene& scene, int width, int height, Projection projection);

  // The editor's view mode, histogram and exposure adaptation (the defaults for headless renders).
  void set_display(const DisplayOptions& display) { display_options_ = display; }
  const DisplayOptions& display() const noexcept { return display_options_; }
  const ExposureInfo& exposure() const noexcept { return exposure_; }

  // Forgets what the LUTs were built for, so the next Render rebuilds every LUT it needs (benchmarks).
  void InvalidateLuts();
  void set_overrides(const RendererOverrides& overrides) { overrides_ = overrides; }
  // New base LUT sizes (the defaults: Hillaire 2020's); a Render uses them times the scene's
  // render.lut_scale (LutSizes::Scaled). The LUTs are re-created and rebuilt by the next Render that
  // needs other sizes than the last (nothing when unchanged).
  void SetLutSizes(const LutSizes& sizes) { lut_sizes_ = sizes; }
  const LutSizes& lut_sizes() const noexcept { return lut_sizes_; }
  // The sizes the LUTs have now (the last LUT render's: base x scale).
  const LutSizes& built_lut_sizes() const noexcept { return built_lut_sizes_; }

  // Linear radiance RGBA (alpha 1), width * height * 4 floats, row 0 at the top. Finite everywhere.
  std::vector<float> ReadLinearRgba() const;
  // Distance (km) from the camera to the terrain along each pixel's ray, row 0 at the top; +infinity
  // where no terrain covers the pixel (or the terrain pass did not run).
  std::vector<float> ReadTerrainDistanceKm() const;
  // The texels (RGBA floats, row 0 = the texture's first row) of the 2D LUT read through `sampler` (e.g.
  // "sky_irradiance_lut"), with its size; empty when it does not exist yet (tests).
  std::vector<float> ReadLut(std::string_view sampler, int* width, int* height) const;
  // Exposed, tone-mapped, sRGB-encoded, dithered RGBA8, row 0 at the top.
  std::vector<std::uint8_t> ReadDisplayRgba8() const;

  // Draws the display image over the default framebuffer's rectangle (x, y, width, height) (GL's
  // window coordinates: y from the bottom), scaled with linear filtering (the editor's viewport; the
  // image may be rendered at a lower resolution).
  void BlitDisplayToDefault(int x, int y, int width, int height) const;
  void BlitDisplayToDefault(int width, int height) const { BlitDisplayToDefault(0, 0, width, height); }

  const RenderInfo& info() const noexcept { return info_; }
  const FrameReport& report() const noexcept { return report_; }
  const gl::GpuTimer& timer() const noexcept { return timer_; }
  const TerrainMeshBuffers& terrain_mesh() const noexcept { return terrain_mesh_; }
  // The shadow map's frame of the last Render (nothing when no terrain shadow was drawn).
  const std::optional<core::TerrainShadowFrame>& shadow_frame() const noexcept { return shadow_frame_; }
  gl::GpuTimer& timer() noexcept { return timer_; }

 private:
  // The camera's position, the sun and the camera's orientation and field of view (SkyParams' members), on
  // which the view-dependent caches key.
  struct ViewFrame {
    glm::vec4 camera_from_center_km{0.0f};
    glm::vec4 sun_direction{0.0f};
    glm::vec4 camera_forward{0.0f};
    glm::vec4 camera_right{0.0f};
    glm::vec4 camera_up{0.0f};
    // `params`' frame; without `orientation` its forward, right and up stay zero.
    static ViewFrame Of(const SkyParams& params, bool orientation = true);
    bool operator==(const ViewFrame&) const = default;
  };
  // What a LUT's content depends on: the atmosphere and the variant, and for the view LUTs the camera's
  // position and the sun (the sky view), plus its orientation and field of view (the aerial perspective).
  // Members a LUT does not depend on stay zero.
  struct LutKey {
    core::Atmosphere atmosphere;
    gl::Defines defines;
    ViewFrame view;
    int view_samples = 0;
    int rows = 0;  // > 0: only the first `rows` rows drawn (the sky-view LUT's sky half; the irradiance's read)
    int column_first = 0;  // column_count > 0: the rows above the first drawn only over these columns
    int column_count = 0;
    bool operator==(const LutKey&) const = default;
  };
  // A LUT's textures (one, or the aerial-perspective volume's three), the framebuffer that writes them (a
  // 3D LUT's: 2D atlases of its slices, copied into the textures), and what they were last built for.
  // The 3D LUT's pieces are summed into a second set of atlases (scan_atlas, by scan_framebuffer), which
  // the textures are copied from.
  struct LutTarget {
    std::vector<gl::Texture> textures;
    std::vector<gl::Texture> atlas;
    std::vector<gl::Texture> scan_atlas;
    bool blocks = false;  // a 2D LUT drawn in blocks of its rows, a tile of the atlas each (DrawLutPass)
    gl::Framebuffer framebuffer;
    gl::Framebuffer scan_framebuffer;
    std::optional<LutKey> built_for;
  };
  static constexpr std::size_t kLutCount = 5;

  void EnsureTargets(int width, int height);
  void EnsureLutTargets();
  LutSizes lut_sizes_;
  LutSizes built_lut_sizes_;  // what luts_ were created at
  // The LUT method's passes, from the pass table in dependency order: each runs when the frame needs it
  // and what it was built for differs, or a LUT it reads was rebuilt this frame.
  // sky_half_only: the sky-view LUT's rows above the horizon alone (the sky pass marches the ground's).
  void UpdateLuts(const core::Scene& scene, const SkyParams& params, const gl::Defines& defines,
                  bool sky_view, bool sky_half_only, bool terrain, bool shadow_changed);
  // The terrain_shadow pass: each cascade's depth map from the mesh's groups that can cast into it.
  // Draws the cascades flagged in `redraw` (their maps in shadow_maps_ and the block already set for them).
  void DrawTerrainShadow(const gl::Program& program, const core::TerrainShadowFrame& frame,
                         const glm::dvec3& camera_km, const std::array<bool, core::kShadowCascades>& redraw);
  // Points every active sampler of `program` at its texture (the LUTs that exist, the terrain's distance,
  // the HDR image); throws gl::GlError naming a sampler that has none, which would silently read unit 0,
  // or one that `pass`'s row of the pass table does not list among what it reads.
  void BindSamplers(const gl::Program& program, std::string_view pass) const;
  // rows > 0: only the first `rows` rows of a 2D LUT (the ground's row of the sky irradiance). A 3D LUT
  // passes its scan: the program that sums the pieces `program` drew (aerial_scan.frag.glsl).
  // A 3D LUT: rows > 0 draws only the first `rows` rows of every slice (the rest of its sums 0), and the
  // rows from above_row up with `above` instead of `program` when it is given. A 2D LUT drawn in blocks:
  // column_count > 0 draws its rows above the first only over [column_first, column_first + column_count).
  void DrawLutPass(const gl::Program& program, const char* pass, LutTarget& target, int width, int height,
                   int depth, int rows = 0, const gl::Program* scan = nullptr, const gl::Program* above = nullptr,
                   int above_row = 0, int column_first = 0, int column_count = 0);
  // Every texel the LUT's framebuffer writes to 0 (a 2D LUT's textures; a 3D LUT's atlas).
  void ClearLut(LutTarget& lut);

  gl::ProgramCache programs_;
  gl::VertexArray empty_;
  // Screen regions drawn as cones of directions (core::ConeTriangles): the sky pass's (the ground's cone,
  // then the sun's), then the composite's far mask (the volume's sphere over the view); rebuilt when what
  // they depend on changes (the camera, the sun, the planet's radius, the image's size, which are wanted).
  struct ScreenConesKey {
    struct Wanted {
      bool sky_regions = false;
      bool sun_disk = false;
      bool far_mask = false;
      bool operator==(const Wanted&) const = default;
    } wanted;
    ViewFrame view;
    double planet_radius_km = 0.0;
    double sun_angular_radius_deg = 0.0;
    int width = 0;
    int height = 0;
    bool operator==(const ScreenConesKey&) const = default;
  };
  struct ScreenCones {
    std::optional<ScreenConesKey> key;
    std::size_t ground_inner_vertices = 0;  // [0, inner): the ground's cone's core, then its band
    std::size_t ground_vertices = 0;    // [0, ground): the ground's cone
    std::size_t region_vertices = 0;    // [ground, region): the sun's cone
    std::size_t far_mask_vertices = 0;  // then this many of the far mask
  };
  void UpdateScreenCones(const core::Scene& scene, const SkyParams& params, int width, int height,
                         ScreenConesKey::Wanted wanted);
  ScreenCones screen_cones_;
  gl::Buffer sky_regions_;
  gl::VertexArray sky_regions_array_;
  gl::UniformBuffer<SkyParams> params_;
  gl::Texture hdr_;
  gl::Texture terrain_distance_;    // R32F: km to the terrain along the pixel's ray, 0 where there is none
  gl::Texture terrain_normal_;      // RGBA32F: rgb the terrain's unit normal where the distance is written
  gl::Renderbuffer depth_stencil_;  // terrain depth test (32-bit float); stencil 1 where terrain covers
  gl::Framebuffer hdr_target_;      // hdr_ + depth_stencil_
  gl::Texture hdr_unfiltered_;      // antialias: a copy of hdr_ before the filter
  gl::Framebuffer hdr_unfiltered_target_;
  gl::Framebuffer terrain_target_;  // terrain_distance_, terrain_normal_ + depth_stencil_
  TerrainMeshBuffers terrain_mesh_;
  // The terrain's shadow map (core::kShadowCascades layers of DEPTH32F), a framebuffer per layer, its block.
  gl::Texture shadow_map_;
  std::array<gl::Framebuffer, core::kShadowCascades> shadow_targets_;
  gl::UniformBuffer<ShadowParams> shadow_params_;
  std::optional<core::TerrainShadowFrame> shadow_frame_;
  std::array<std::optional<TerrainShadowKey>, core::kShadowCascades> shadow_keys_;
  std::array<ShadowCascadeMap, core::kShadowCascades> shadow_maps_{};
  gl::Texture display_;
  gl::Framebuffer display_target_;
  // The exposure pass (auto exposure, the histogram): log2 luminance per block; what the last frame used.
  void MeasureExposure(const gl::Program& program);
  int exposure_block_ = 1;
  gl::Texture exposure_measure_;
  gl::Framebuffer exposure_target_;
  DisplayOptions display_options_;
  ExposureInfo exposure_;
  std::optional<double> adapted_ev_;  // auto exposure's last value (adapt_dt_s steps from it)
  gl::GpuTimer timer_;
  RenderInfo info_;
  FrameReport report_;
  RendererOverrides overrides_;

  // The LUTs (created on the first LUT render), by the pass table's order.
  std::array<LutTarget, kLutCount> luts_;
};

}  // namespace sky::render
