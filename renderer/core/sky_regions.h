// The sky pass's screen regions as geometry (docs/conventions.md, "The sky pass's regions"): a software
// rasterizer (Mesa's llvmpipe) runs both sides of every branch on every pixel, so the sky pass's ground
// shading and sun-disk code would cost every sky pixel. Instead the renderer draws the full program only
// over a cone of directions that holds every ray hitting the planet's sphere, a program with the sun disk
// only over a cone around the sun, and the open sky's program elsewhere (renderer/sky_renderer.cpp). Each
// cone is drawn as triangles of directions from the camera: the pixels a planar triangle with vertices at
// unit directions a, b, c covers are exactly the rays in the spherical triangle abc. GL-free; double.
#pragma once

#include <cstddef>
#include <glm/vec3.hpp>
#include <vector>

namespace sky::core {

// Unit directions, three per triangle, whose spherical triangles together cover every direction within
// `half_angle_rad` of the unit `axis` (0 < half_angle <= pi): rings of `around` vertices, the outer one
// pushed out so that its great-circle edges stay outside the cone (for a cone narrower than a hemisphere
// tan(outer) = tan(half_angle) / cos(pi / around); wider, the edges already bulge outward), and inner rings
// no more than 30 degrees apart so that no triangle nears a hemisphere.
std::vector<glm::dvec3> ConeTriangles(const glm::dvec3& axis, double half_angle_rad, int around = 64);

// The same cover in two parts, for a region whose core needs no per-pixel test: first a disc of directions
// within `inner_half_angle_rad` of the axis (its outer ring not pushed out: for a ring narrower than a
// hemisphere each great-circle edge between neighbours comes nearer the axis, so the disc lies inside that
// cone), then the band from that ring to ConeTriangles' pushed outer ring for `half_angle_rad`, sharing the
// ring's points (no gap between them). Together they cover every direction within half_angle_rad.
// *inner_vertices: where the disc ends (0 when inner_half_angle_rad <= 0: the band is then the whole fan).
std::vector<glm::dvec3> SplitConeTriangles(const glm::dvec3& axis, double inner_half_angle_rad, double half_angle_rad,
                                           std::size_t* inner_vertices, int around = 64);

// The cone of the rays from a camera at `camera_from_center` (km) that hit the planet's sphere of
// `radius_km`: axis toward the centre, half-angle asin(R / r) (a hemisphere at r <= R), widened by
// `margin_rad` (the float shaders' own ground test errs by far less than a pixel).
struct Cone {
  glm::dvec3 axis{0.0, -1.0, 0.0};
  double half_angle_rad = 0.0;
};
Cone GroundCone(const glm::dvec3& camera_from_center, double radius_km, double margin_rad);

// The first row of an n x n grid of a perspective camera's directions, column (i, j) along forward +
// (2 i / (n - 1) - 1) right + (2 j / (n - 1) - 1) up (j counted upward: the aerial-perspective volume's
// froxel columns), from which every direction's ray, at any distance, stays farther than `floor_radius_km`
// from the planet's centre (`camera_from_center`, km): rows j..n-1 all do, at their n columns and three
// points between each two, and row j - 1 does not. n when the top row does not (or the camera is not above
// that sphere). The volume's light shafts lie below the hills' top, and so does every terrain pixel.
int FirstRowAboveSphere(const glm::dvec3& camera_from_center, const glm::dvec3& forward, const glm::dvec3& right,
                        const glm::dvec3& up, double floor_radius_km, int n);

// True when unit `direction` lies within `cone` (the definition the tests check ConeTriangles with).
bool InCone(const Cone& cone, const glm::dvec3& direction);

// True when unit `direction` lies in the spherical triangle of unit directions a, b, c.
bool InSphericalTriangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& direction);

}  // namespace sky::core
