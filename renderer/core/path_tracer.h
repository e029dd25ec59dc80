// The multiple-scattering reference: an unbiased double-precision Monte Carlo path tracer (delta
// tracking, ratio-tracked next-event estimation toward the sun, Lambertian ground). The oracle for
// multiple scattering, as ReferenceIntegrator is for single scattering; same scene conventions.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "renderer/core/atmosphere.h"
#include "renderer/core/reference_integrator.h"
#include "renderer/core/scene.h"

namespace sky::core {

struct PathTracerOptions {
  std::uint64_t seed = 1;
  long paths = 4096;           // paths per direction and per channel (each channel is traced alone)
  int max_order = 64;          // interactions (volume scatterings and ground reflections) per path
  int roulette_order = 4;      // Russian roulette on the throughput after this many interactions
  bool include_ground = true;  // false: a black ground, as ReferenceIntegrator::SingleScattering
  unsigned threads = 1;        // 0: std::thread::hardware_concurrency(); results do not depend on it
};

struct RadianceEstimate {
  Rgb radiance;        // mean over the paths, per unit sun irradiance times `sun_irradiance`
  Rgb standard_error;  // of the mean, from the sample variance (infinite with fewer than 2 paths)
  long paths = 0;      // per channel
};

class PathTracer {
 public:
  explicit PathTracer(const Atmosphere& atmosphere, PathTracerOptions options = {});

  const PathTracerOptions& options() const { return options_; }

  // Radiance reaching `camera_km` from the view direction, by scattering orders 1..max_order
  // (Rayleigh + Mie, ozone absorption, the planet's shadow and, with include_ground, the
  // Lambertian ground seen directly or through the air). The sun is a delta light: no sun disk.
  // Cameras below the ground are clamped onto it; cameras in space start where the ray enters the
  // atmosphere (ReferenceIntegrator::ViewSegment). `direction_index` selects the random streams:
  // the same (options, inputs, index) give bit-identical results. A channel whose sun irradiance
  // is 0 is not traced (radiance and standard error 0).
  RadianceEstimate Radiance(const glm::dvec3& camera_km, const glm::dvec3& view_direction,
                            const glm::dvec3& sun_direction, const Rgb& sun_irradiance,
                            std::uint64_t direction_index = 0) const;

  // One estimate per view direction; element i equals Radiance(..., direction_index = i).
  std::vector<RadianceEstimate> RadianceBatch(const glm::dvec3& camera_km,
                                              const std::vector<glm::dvec3>& view_directions,
                                              const glm::dvec3& sun_direction,
                                              const Rgb& sun_irradiance) const;

  // The altitude levels (km) bounding the shells of the piecewise-constant majorant.
  const std::vector<double>& majorant_levels() const { return levels_; }

 private:
  struct Context;
  double TracePath(const Context& context, int channel, std::uint64_t stream) const;

  Atmosphere atmosphere_;
  PathTracerOptions options_;
  ReferenceIntegrator geometry_;  // its ViewSegment and ClampAboveGround: the reference's conventions
  glm::dvec3 center_;
  double radius_;
  double top_radius_;
  std::vector<double> levels_;
};

// Samplers of the scattering cosine (between the incident and scattered propagation directions)
// from uniform numbers in [0, 1), with exactly the densities of atmosphere.h's phase functions
// times 2π. Exposed for the tests.
double SampleRayleighCos(double u);
double SampleHenyeyGreensteinCos(double u, double g);
// Rejection from a Henyey–Greenstein proposal: `uniform` is called for as many numbers as it needs.
template <class Uniform>
double SampleCornetteShanksCos(double g, Uniform&& uniform) {
  // CS = HG * 1.5 (1 + mu^2) / (2 + g^2) <= HG * 3 / (2 + g^2): accept with (1 + mu^2) / 2;
  // the acceptance rate is (2 + g^2) / 3 >= 2/3.
  for (;;) {
    const double mu = SampleHenyeyGreensteinCos(uniform(), g);
    if (2.0 * uniform() < 1.0 + mu * mu) return mu;
  }
}

}  // namespace sky::core
