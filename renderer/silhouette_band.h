// The rows of a perspective image where the terrain's silhouette against the sky can lie (the silhouette
// filter, render.antialias, resources/shaders/antialias.frag.glsl, runs only there), where it can lie beyond
// the aerial-perspective volume (the composite marches only there), and the rows of terrain and of sky.
#pragma once

#include "renderer/core/scene.h"
#include "renderer/sky_params.h"

namespace sky::render {

// Image rows counted from the bottom (gl_FragCoord.y), inclusive; empty when lo > hi.
struct RowBand {
  int lo = 0;
  int hi = -1;
  bool empty() const noexcept { return lo > hi; }
};

// Sky is seen only above the planet sphere's horizon (the terrain covers the sphere and rises above it,
// 0 <= h <= terrain.max_height_km, core/terrain.h): elevations above -acos(R / r) at the camera's radius r.
// Terrain lies inside the sphere of radius R + max_height (a ball: its triangles too), so a camera above it
// sees the terrain only below that sphere's horizon, -acos((R + H) / r); a camera below it anywhere. A row
// belongs to the band when the range of elevations over its pixels' whole height (exact along its bottom and
// top lines, from their two ends and the extremum between them) meets [sky's lowest, terrain's highest],
// plus 2 rows each side: the silhouette pixel's neighbour across the edge, and rounding. `params` is the
// frame's (its camera basis and position).
RowBand SilhouetteRows(const core::Scene& scene, const SkyParams& params, int height);

// The rows where the terrain can lie farther than `depth_km` from the camera (the aerial-perspective
// volume's depth: the composite marks and marches those pixels): elevations between the ray that meets the
// planet's sphere at that distance (every lower ray meets the sphere, and the terrain over it, nearer) and
// the terrain ball's horizon (a camera inside the ball: the ray that leaves it at that distance), plus 2
// rows each side. Empty when no terrain can be that far.
RowBand FarTerrainRows(const core::Scene& scene, const SkyParams& params, int height, double depth_km);

// The rows where the terrain can lie (below the terrain ball's horizon: every row for a camera inside the
// ball), and where the sky can (above the planet sphere's horizon), plus 2 rows each side: the composite's
// and the open sky's full-screen draws are scissored to them.
RowBand TerrainRows(const core::Scene& scene, const SkyParams& params, int height);
RowBand SkyRows(const core::Scene& scene, const SkyParams& params, int height);

// The first of the aerial-perspective volume's `rows` froxel rows (its columns' rays, core::FirstRowAboveSphere)
// from which every ray stays 10 m (the shaders' float altitudes) above the hills' top: those rows hold no
// terrain pixel and cross no light shaft. `rows` (none) unless the image's up is the sky's up
// (cos pitch > 1.05 |sin pitch| |up|^2), where a pixel between two rows looks between their elevations.
int VolumeFirstRowAboveHills(const core::Scene& scene, const SkyParams& params, int rows);

// The rows whose pixels' elevations (over each row's whole height) meet [sin_low, sin_high] (sines of the
// elevation at the camera), plus 2 rows each side; empty when none does.
RowBand RowsMeetingElevations(const SkyParams& params, int height, double sin_low, double sin_high);

}  // namespace sky::render
