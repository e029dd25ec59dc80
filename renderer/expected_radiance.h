// What the renderer should show in a direction, computed in double by the CPU reference: single
// scattering up to where the ray ends (top of the atmosphere, the planet's ground, or a terrain surface
// at a given distance) plus that surface's shading seen through the air, with the renderer's documented
// shading model (docs/conventions.md). The oracle the GPU tests and `skyeditor report` compare with; it
// shares no code with the shaders. The sun disk is not included.
#pragma once

#include <glm/vec3.hpp>
#include <optional>

#include "renderer/core/reference_integrator.h"
#include "renderer/core/scene.h"
#include "renderer/core/terrain.h"

namespace sky::render {

// Radiance from RenderedCameraKm(scene) along the unit `direction` for the scene's sun. With
// `terrain_distance_km`, the ray ends on the terrain there, with TerrainAlbedoAt and `terrain_normal`
// (the normal the rasterizer interpolates, core::IntersectTerrainMesh's), or without one the smooth
// surface's (core::TerrainNormal); otherwise it ends on the planet's ground or in space.
// `casters`: the terrain mesh that shadows the sun (the renderer's, TerrainMeshBuffers::mesh()), within the
// reach of the renderer's shadow map (core::FitTerrainShadow for the scene; none where it fits no map): with
// render.terrain_shadows the surface's sunlight is 0 where core::TerrainHidesSun, with render.light_shafts
// the air's single scattering too (core::SunOccluder).
glm::dvec3 ExpectedRadiance(const core::ReferenceIntegrator& reference, const core::Scene& scene,
                            const glm::dvec3& direction,
                            std::optional<double> terrain_distance_km = std::nullopt,
                            std::optional<glm::dvec3> terrain_normal = std::nullopt,
                            const core::TerrainMesh* casters = nullptr);

// The terrain's albedo at a surface point (scene coordinates, km) with unit normal `normal`, as the terrain
// pass computes it: core::TerrainAlbedo at the point's altitude above the sphere (>= 0) and N.up with the
// radial up there.
core::Rgb TerrainAlbedoAt(const core::Scene& scene, const glm::dvec3& point, const glm::dvec3& normal);

// Radiance leaving a Lambertian surface point lit by the sun through the air and by the sky, per the
// renderer's model: albedo / pi x E x (T_sun(p) max(0, N.L) + E_sky(h, mu_s) (1 + N.up) / 2), E_sky the
// single-scattered sky's irradiance on a horizontal surface (core::SkyIrradianceTable, the renderer's
// nodes and interpolation).
// sun_visible false: the terrain hides the sun (the sky light stays).
glm::dvec3 SurfaceRadiance(const core::ReferenceIntegrator& reference, const core::Scene& scene,
                           const glm::dvec3& point, const glm::dvec3& normal, const core::Rgb& albedo,
                           bool sun_visible = true);

}  // namespace sky::render
