// The SkyParams uniform block (std140) of the sky passes, mirrored field by field from
// resources/shaders/atmosphere_common.glsl, and the pixel -> view direction mappings they use.
#pragma once

#include <array>
#include <cstddef>
#include <glm/vec3.hpp>
#include <optional>
#include <glm/vec4.hpp>
#include <string>
#include <string_view>

#include "renderer/core/scene.h"
#include "renderer/core/terrain_shadow.h"

namespace sky::render {

enum class Projection { kPerspective, kEquirect };

struct alignas(16) SkyParams {
  glm::vec4 camera_from_center_km;  // xyz: camera - planet centre (km), above ground; w: length (km)
  glm::vec4 camera_forward;         // xyz: unit view direction at the image centre; w: unused
  glm::vec4 camera_right;           // xyz: camera right times tan(fov_y / 2) * aspect (unitless)
  glm::vec4 camera_up;              // xyz: camera up times tan(fov_y / 2) (unitless)
  glm::vec4 sun_direction;          // xyz: unit vector toward the sun; w: cos of the angular radius
  glm::vec4 sun_irradiance;         // rgb: irradiance; w: disk factor 1/((1 - u/3) x 4 pi sin^2(a/2)) (1/sr,
                                    // the limb-darkened disk's normalisation: renderer/core/sun_disk.h), 0: no disk
  glm::vec4 rayleigh_scattering;    // rgb: scattering (1/km); w: scale height (km)
  glm::vec4 mie_scattering;         // rgb: scattering (1/km); w: scale height (km)
  glm::vec4 mie_extinction;         // rgb: scattering + absorption (1/km); w: g in [-0.999, 0.999]
  glm::vec4 ozone_absorption;       // rgb: absorption at the peak (1/km); w: peak altitude (km)
  glm::vec4 planet;                 // x: ground radius (km); y: atmosphere height (km); z: ozone half
                                    // width (km); w: camera altitude (km, >= 0)
  glm::ivec4 samples;               // x: view samples; y: light samples; z: projection (0 perspective,
                                    // 1 equirect); w: sun disk shown (0 or 1)
  glm::vec4 viewport;               // xy: target size (pixels)
  glm::vec4 camera_position_km;     // xyz: the clamped camera relative to the scene origin (km)
  glm::vec4 ground_albedo;  // rgb: planet ground and terrain albedo; w: unused
  glm::vec4 lut_params;             // x: aerial-perspective volume depth kAerialPerspectiveDepthKm (km);
                                    // yzw: unused
};
static_assert(sizeof(SkyParams) == 16 * 16);

// Every member of the block by its GLSL name, with its C++ offset: a GL test compares each with the
// offset the driver reports for the std140 block (tests/renderer/shader_interface_test.cpp).
struct UniformMember {
  const char* name;
  std::size_t offset;
};
inline constexpr UniformMember kSkyParamsMembers[] = {
    {"camera_from_center_km", offsetof(SkyParams, camera_from_center_km)},
    {"camera_forward", offsetof(SkyParams, camera_forward)},
    {"camera_right", offsetof(SkyParams, camera_right)},
    {"camera_up", offsetof(SkyParams, camera_up)},
    {"sun_direction", offsetof(SkyParams, sun_direction)},
    {"sun_irradiance", offsetof(SkyParams, sun_irradiance)},
    {"rayleigh_scattering", offsetof(SkyParams, rayleigh_scattering)},
    {"mie_scattering", offsetof(SkyParams, mie_scattering)},
    {"mie_extinction", offsetof(SkyParams, mie_extinction)},
    {"ozone_absorption", offsetof(SkyParams, ozone_absorption)},
    {"planet", offsetof(SkyParams, planet)},
    {"samples", offsetof(SkyParams, samples)},
    {"viewport", offsetof(SkyParams, viewport)},
    {"camera_position_km", offsetof(SkyParams, camera_position_km)},
    {"ground_albedo", offsetof(SkyParams, ground_albedo)},
    {"lut_params", offsetof(SkyParams, lut_params)},
};
static_assert(offsetof(SkyParams, camera_forward) == 16);
static_assert(offsetof(SkyParams, sun_direction) == 64);
static_assert(offsetof(SkyParams, rayleigh_scattering) == 96);
static_assert(offsetof(SkyParams, planet) == 160);
static_assert(offsetof(SkyParams, samples) == 176);
static_assert(offsetof(SkyParams, viewport) == 192);
static_assert(offsetof(SkyParams, camera_position_km) == 208);
static_assert(offsetof(SkyParams, ground_albedo) == 224);
static_assert(offsetof(SkyParams, lut_params) == 240);

// The ShadowParams block (std140) of resources/shaders/terrain_shadow.glsl: the terrain shadow map's
// cascades as affine maps from camera-relative km to the map's texture coordinates and depth.
struct alignas(16) ShadowParams {
  glm::vec4 shadow_u[core::kShadowCascades];      // xyz: u / (2 half side) (1/km); w: 0.5 - centre_u / (2 half side)
  glm::vec4 shadow_v[core::kShadowCascades];      // the same for v
  glm::vec4 shadow_depth[core::kShadowCascades];  // xyz: -sun / (2 depth range) (1/km); w: 0.5 + the camera's
                                                  // travel since the map was drawn, along -sun / (2 depth range)
  glm::vec4 shadow_radius;                        // per cascade: receivers nearer than this (km)
  glm::vec4 shadow_texel;                         // per cascade: a texel's side (km)
  glm::vec4 shadow_options;  // x: cascades in use (0: no terrain shadow); y: blend fraction; z: the hills'
                             // highest altitude (km)
};
static_assert(core::kShadowCascades == 4, "terrain_shadow.glsl declares four cascades");
static_assert(sizeof(ShadowParams) == 15 * 16);
inline constexpr UniformMember kShadowParamsMembers[] = {
    {"shadow_u[0]", offsetof(ShadowParams, shadow_u)},
    {"shadow_v[0]", offsetof(ShadowParams, shadow_v)},
    {"shadow_depth[0]", offsetof(ShadowParams, shadow_depth)},
    {"shadow_radius", offsetof(ShadowParams, shadow_radius)},
    {"shadow_texel", offsetof(ShadowParams, shadow_texel)},
    {"shadow_options", offsetof(ShadowParams, shadow_options)},
};

// A cascade's map as it was drawn: the cascade (its centre relative to `origin_km`) and the camera position
// it was drawn from (scene coordinates, km).
struct ShadowCascadeMap {
  core::ShadowCascade cascade;
  glm::dvec3 origin_km{0.0};
};

// The block for the maps of a frame's light (core::FitTerrainShadow's sun, axes and depth range) seen
// from the camera at `camera_km`: each cascade's mapping moved by the camera's travel since its map was
// drawn, in double; `hills_km` the terrain's highest altitude. Without a frame, no cascade is in use (every
// point lit).
ShadowParams MakeShadowParams(const std::optional<core::TerrainShadowFrame>& frame,
                              const std::array<ShadowCascadeMap, core::kShadowCascades>& maps,
                              const glm::dvec3& camera_km, double hills_km);

// The LUT method's aerial-perspective volume reaches this far from the camera (km); terrain beyond it
// marches its view ray instead (Hillaire 2020's demo: 32 slices of 4 km nominal).
inline constexpr double kAerialPerspectiveDepthKm = 128.0;


// With terrain enabled, a camera below the terrain's surface (or less than this above it) is lifted
// along its radius to this height above the surface (km): a camera inside a hill would see only the
// hill's inside.
inline constexpr double kCameraAboveTerrainKm = 0.01;

// The terrain pass's near plane (km; reversed-Z: depth = near / w) and the range of its log-depth fallback,
// log2(t / near) / log2(far / near) of the distance t along the pixel's ray. The shaders get them from
// the generated chunk below.
inline constexpr double kNearDepthKm = 1e-3;
inline constexpr double kFarDepthKm = 1e5;

// The chunk name under which programs list the constants C++ and GLSL share, and its text: one
// "const float NAME = VALUE;" per constant here that a shader uses (kNearDepthKm, kFarDepthKm, and
// core::kTerrainSlopeBlendDeg of renderer/core/terrain_albedo.h, core::kLimbDarkeningU of
// renderer/core/sun_disk.h), so they
// are written once. (The other shared values travel in the uniform block, written from C++.)
inline constexpr std::string_view kSharedConstantsChunk = "<shared constants>";
std::string SharedConstantsGlsl();

// The camera position the renderer uses (km, relative to the scene origin, double): moved onto the
// ground if below it, and with terrain enabled above the terrain below it by min(height,
// kCameraAboveTerrainKm) if below that (on the plains, where the terrain is the ground, by nothing).
glm::dvec3 RenderedCameraKm(const core::Scene& scene);

// The block for `scene` drawn at width x height, for the camera RenderedCameraKm places; its position
// relative to the planet centre and its altitude are computed in double first.
SkyParams MakeSkyParams(const core::Scene& scene, int width, int height, Projection projection);

// The view direction through the centre of pixel (column i, row j; row 0 at the top), in double,
// exactly as the sky shader maps it.
// Equirect: azimuth -180 + 360 (i + 0.5) / W, elevation 90 - 180 (j + 0.5) / H.
glm::dvec3 EquirectDirection(int i, int j, int width, int height);
// Perspective: from the camera's yaw, pitch and vertical field of view, aspect W / H.
glm::dvec3 PerspectiveDirection(const core::Camera& camera, int i, int j, int width, int height);

}  // namespace sky::render
