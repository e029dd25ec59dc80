// The CPU reference: double-precision single scattering by adaptive Gauss–Kronrod quadrature
// (Boost.Math), split at every feature of the integrand. The oracle for every GPU test; it shares
// no code with the shaders, only the scene structs and the geometry/physics primitives.
#pragma once

#include <functional>
#include <glm/vec3.hpp>
#include <limits>

#include "renderer/core/atmosphere.h"
#include "renderer/core/scene.h"

namespace sky::core {

struct ReferenceOptions {
  double relative_tolerance = 1e-8;  // per integral, relative to its L1 norm
  unsigned max_depth = 12;           // bisection depth of the adaptive quadrature
  long max_subdivisions = 1000;      // bisections per integral: bounds the work on degenerate geometry
};

// An occluder of the sun besides the planet (the terrain): whether it hides the sun from a point, and the
// altitude above which it cannot (its highest point). The reference finds where along a view ray the
// visibility changes by testing it every `step_km` below that altitude and bisecting each change, and
// integrates each piece between them as lit or dark: a shadow narrower than the step can be missed.
struct SunOccluder {
  std::function<bool(const glm::dvec3& point_km)> hides_sun;
  double top_altitude_km = 0.0;
  double step_km = 0.05;
};

class ReferenceIntegrator {
 public:
  explicit ReferenceIntegrator(const Atmosphere& atmosphere, ReferenceOptions options = {});

  const Atmosphere& atmosphere() const { return atmosphere_; }

  // Integrated densities (km) of each constituent along the straight segment a -> b.
  Densities DensityIntegral(const glm::dvec3& a, const glm::dvec3& b) const;
  // Optical depth (dimensionless, per channel) and transmittance along a -> b. The segment is
  // taken as given: the planet does not block it.
  Rgb OpticalDepth(const glm::dvec3& a, const glm::dvec3& b) const;
  Rgb Transmittance(const glm::dvec3& a, const glm::dvec3& b) const;
  // Transmittance from a point to the top of the atmosphere along a unit direction; 0 when the
  // ray hits the ground. Points below the ground are moved up onto it first.
  Rgb TransmittanceToSpace(const glm::dvec3& point, const glm::dvec3& direction) const;

  // Single-scattered radiance (per unit of sun irradiance times `sun_irradiance`) reaching
  // `camera_km` from the unit view direction: Rayleigh + Mie, with ozone absorption, the
  // planet's shadow on the sun path and a black ground. Cameras below the ground are clamped
  // onto it; cameras in space integrate from where the ray enters the atmosphere.
  // `max_distance_km` ends the view ray earlier (at a terrain surface), measured from the clamped camera.
  // `occluder`: the sun is hidden from the points it says (the terrain's shadow in the air, light shafts).
  Rgb SingleScattering(const glm::dvec3& camera_km, const glm::dvec3& view_direction,
                       const glm::dvec3& sun_direction, const Rgb& sun_irradiance,
                       double max_distance_km = std::numeric_limits<double>::infinity(),
                       const SunOccluder* occluder = nullptr) const;

  // The view-ray segment [t_begin, t_end] inside the atmosphere and above the ground, if any.
  struct Segment {
    glm::dvec3 origin;  // the clamped camera position
    double t_begin;
    double t_end;
    bool hits_ground;
  };
  bool ViewSegment(const glm::dvec3& camera_km, const glm::dvec3& view_direction, Segment* segment) const;

  // The camera position with its altitude clamped to be at or above the ground.
  glm::dvec3 ClampAboveGround(const glm::dvec3& position_km) const;

 private:
  Atmosphere atmosphere_;
  ReferenceOptions options_;
  glm::dvec3 center_;
  double radius_;
  double top_radius_;
};

}  // namespace sky::core
