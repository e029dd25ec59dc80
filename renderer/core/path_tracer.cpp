// Monte Carlo multiple scattering; see path_tracer.h. Each RGB channel is traced on its own paths
// with its own majorant (no spectral weights to blow up when the channels' coefficients differ).
// Free flights: delta tracking (Woodcock et al. 1965); sun transmittance: ratio tracking (Novák et
// al. 2014, "Residual ratio tracking for estimating attenuation in participating media", §3).
#include "renderer/core/path_tracer.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <thread>

#include "renderer/core/geometry.h"

namespace sky::core {
namespace {

// Count, mean and sum of squared deviations of one channel's path values: Welford's update within
// a block, Chan et al. 1979's pairwise combination across blocks (exact zeros for constant values,
// unlike sum-of-squares differences).
struct Moments {
  double n = 0.0;
  double mean = 0.0;
  double m2 = 0.0;
  void Add(double x) {
    n += 1.0;
    const double d = x - mean;
    mean += d / n;
    m2 += d * (x - mean);
  }
  void Merge(const Moments& o) {
    if (o.n == 0.0) return;
    const double total = n + o.n;
    const double d = o.mean - mean;
    mean += d * (o.n / total);
    m2 += o.m2 + d * d * (n * o.n / total);
    n = total;
  }
};

// Per-path random streams: splitmix64 (Steele, Lea and Flood 2014), seeded by hashing
// (seed, direction index, path, channel), so no result depends on threads or call order.
std::uint64_t Mix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

class Rng {
 public:
  explicit Rng(std::uint64_t stream) : state_(stream) {}
  double Uniform() {  // in [0, 1): the splitmix64 sequence Mix(s), Mix(s + gamma), ...
    const std::uint64_t z = Mix(state_);
    state_ += 0x9E3779B97F4A7C15ull;
    return static_cast<double>(z >> 11) * 0x1.0p-53;
  }
  double Exponential() { return -std::log1p(-Uniform()); }  // rate 1; finite since 1 - u > 0

 private:
  std::uint64_t state_;
};

std::uint64_t StreamSeed(std::uint64_t seed, std::uint64_t direction, std::uint64_t path, int channel) {
  return Mix(Mix(Mix(seed) ^ direction) ^ ((path << 2) | static_cast<std::uint64_t>(channel)));
}

// A ray with the stable altitude function of the reference integrator: h(t) = h0 + t (t + 2b) /
// (r(t) + r0), which keeps full relative precision in the increment (reference_integrator.cpp).
struct Ray {
  Ray(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& center, double radius)
      : origin(o), direction(d), r0(glm::length(o - center)), b(glm::dot(o - center, d)), h0(r0 - radius) {}
  double Altitude(double t) const {
    const double q = t * (t + 2.0 * b);
    return h0 + q / (SafeSqrt(r0 * r0 + q) + r0);
  }
  glm::dvec3 At(double t) const { return origin + t * direction; }
  glm::dvec3 origin;
  glm::dvec3 direction;
  double r0;
  double b;
  double h0;
};

// Altitudes are computed to ~1e-14 km of relative noise along a ray; the majorant of a piece is
// taken 1e-9 km beyond its altitude range so that rounding can never put sigma_t above it.
constexpr double kAltitudeSlackKm = 1e-9;
// Majorant shells: one per scale height of each exponential constituent, up to where the
// constituent's optical depth along the longest chord falls below this (above, one shell to the
// top holds the thin remainder; the majorant stays a bound there, only looser).
constexpr double kTailOpticalDepth = 1e-2;
constexpr int kMaxLevelsPerConstituent = 256;
constexpr long kBlockPaths = 64;  // paths per work item: the fixed summation order

// Duff et al. 2017, "Building an Orthonormal Basis, Revisited", listing 3.
glm::dvec3 AroundAxis(const glm::dvec3& w, double cos_theta, double phi) {
  const double sign = std::copysign(1.0, w.z);
  const double a = -1.0 / (sign + w.z);
  const double b = w.x * w.y * a;
  const glm::dvec3 u{1.0 + sign * w.x * w.x * a, sign * b, -sign * w.x};
  const glm::dvec3 v{b, sign + w.y * w.y * a, -w.y};
  const double sin_theta = SafeSqrt(1.0 - cos_theta * cos_theta);
  return glm::normalize(sin_theta * std::cos(phi) * u + sin_theta * std::sin(phi) * v + cos_theta * w);
}

double Channel(const Rgb& v, int c) { return v[c]; }

}  // namespace

double SampleRayleighCos(double u) {
  // CDF of 3/8 (1 + mu^2) on [-1, 1]: (mu^3 + 3 mu + 4) / 8 = u. Cardano's root of
  // mu^3 + 3 mu - q = 0, q = 8u - 4: mu = A - 1/A with A^3 = q/2 + sqrt(q^2/4 + 1).
  const double q = 8.0 * u - 4.0;
  const double a = std::cbrt(0.5 * q + std::sqrt(0.25 * q * q + 1.0));
  return ClampCos(a - 1.0 / a);
}

double SampleHenyeyGreensteinCos(double u, double g) {
  // Inverse CDF of the Henyey–Greenstein phase (Henyey and Greenstein 1941; e.g. Pharr et al.,
  // PBRT 4th ed. §11.3.1, with mu the cosine between incident and scattered propagation):
  // mu = (1 + g^2 - s^2) / (2g), s = (1 - g^2) / D, D = 1 - g + 2gu. Rewritten with
  // 1 - s^2 = g (2u - 1 + g)(2 - g + 2gu - g^2) / D^2 so that no 1/g cancels: exact at g = 0.
  const double d = 1.0 - g + 2.0 * g * u;
  return ClampCos(0.5 * g + (2.0 * u - 1.0 + g) * (2.0 - g + 2.0 * g * u - g * g) / (2.0 * d * d));
}

PathTracer::PathTracer(const Atmosphere& atmosphere, PathTracerOptions options)
    : atmosphere_(atmosphere),
      options_(options),
      geometry_(atmosphere),
      center_(PlanetCenter(atmosphere.planet.radius_km)),
      radius_(atmosphere.planet.radius_km),
      top_radius_(atmosphere.planet.radius_km + atmosphere.planet.atmosphere_height_km) {
  const double top = atmosphere.planet.atmosphere_height_km;
  const double longest_chord = 2.0 * SafeSqrt((top_radius_ - radius_) * (top_radius_ + radius_));
  const auto max_of = [](const Rgb& v) { return std::max({v.x, v.y, v.z}); };
  const auto add_exponential = [&](double beta_max, double scale_height_km) {
    if (!(beta_max > 0.0) || !(scale_height_km > 0.0)) return;
    for (int k = 1; k <= kMaxLevelsPerConstituent; ++k) {
      const double level = k * scale_height_km;
      if (level >= top ||
          beta_max * ExponentialDensity(level, scale_height_km) * longest_chord < kTailOpticalDepth)
        break;
      levels_.push_back(level);
    }
  };
  add_exponential(max_of(atmosphere.rayleigh.scattering_per_km), atmosphere.rayleigh.scale_height_km);
  add_exponential(max_of(atmosphere.mie.scattering_per_km + atmosphere.mie.absorption_per_km),
                  atmosphere.mie.scale_height_km);
  if (max_of(atmosphere.ozone.absorption_per_km) > 0.0) {
    const Ozone& o = atmosphere.ozone;
    for (double level : {o.peak_altitude_km - o.half_width_km, o.peak_altitude_km - 0.5 * o.half_width_km,
                         o.peak_altitude_km, o.peak_altitude_km + 0.5 * o.half_width_km,
                         o.peak_altitude_km + o.half_width_km}) {
      if (level > 0.0 && level < top) levels_.push_back(level);
    }
  }
  std::sort(levels_.begin(), levels_.end());
  levels_.erase(std::unique(levels_.begin(), levels_.end()), levels_.end());
}

// What one estimate needs, and the majorant machinery shared by delta and ratio tracking.
struct PathTracer::Context {
  const PathTracer& tracer;
  glm::dvec3 camera;
  glm::dvec3 view;
  glm::dvec3 sun;

  // Extinction and its per-constituent scattering at an altitude, for one channel.
  struct Coefficients {
    double extinction;
    double rayleigh_scattering;
    double mie_scattering;
  };
  Coefficients At(double altitude_km, int c) const {
    const Atmosphere& a = tracer.atmosphere_;
    const Densities d = DensitiesAt(a, altitude_km);
    return {Channel(Extinction(a, d), c), Channel(a.rayleigh.scattering_per_km, c) * d.rayleigh,
            Channel(a.mie.scattering_per_km, c) * d.mie};
  }

  // A bound of sigma_t over altitudes [lo, hi]: the exponential layers at lo (they decrease with
  // altitude), the ozone tent at the point of [lo, hi] closest to its peak. Each term bounds its
  // constituent, so their sum bounds the sum.
  double Majorant(double lo, double hi, int c) const {
    const Atmosphere& a = tracer.atmosphere_;
    const double top = a.planet.atmosphere_height_km;
    lo = std::clamp(lo - kAltitudeSlackKm, 0.0, top);
    hi = std::clamp(hi + kAltitudeSlackKm, 0.0, top);
    Densities bound = DensitiesAt(a, lo);
    bound.ozone = TentDensity(std::clamp(a.ozone.peak_altitude_km, lo, hi), a.ozone.peak_altitude_km,
                              a.ozone.half_width_km);
    return Channel(Extinction(a, bound), c);
  }

  // Break points of [t0, t1]: the closest approach to the centre (altitude is monotone on each
  // side) and the crossings of the majorant levels. Written into `points`, sorted.
  void Pieces(const Ray& ray, double t0, double t1, std::vector<double>* points) const {
    points->clear();
    points->push_back(t0);
    points->push_back(t1);
    const double t_closest = -ray.b;
    if (t_closest > t0 && t_closest < t1) points->push_back(t_closest);
    const double h_min = ray.Altitude(std::clamp(t_closest, t0, t1));
    const double h_max = std::max(ray.Altitude(t0), ray.Altitude(t1));
    const auto first = std::upper_bound(tracer.levels_.begin(), tracer.levels_.end(), h_min);
    for (auto level = first; level != tracer.levels_.end() && *level < h_max; ++level) {
      if (const auto hit =
              IntersectSphere(ray.origin, ray.direction, tracer.center_, tracer.radius_ + *level)) {
        for (double t : {hit->t0, hit->t1}) {
          if (t > t0 && t < t1) points->push_back(t);
        }
      }
    }
    std::sort(points->begin(), points->end());
  }

  // Walks the tentative collisions of [t0, t1] under the piecewise-constant majorant, calling
  // visit(t, majorant) at each until it returns true (then returns true). Memorylessness lets the
  // free path restart at each piece boundary with the next piece's majorant.
  template <class Visit>
  bool Track(const Ray& ray, double t0, double t1, int c, Rng& rng, std::vector<double>& points,
             const Visit& visit) const {
    Pieces(ray, t0, t1, &points);
    for (size_t i = 0; i + 1 < points.size(); ++i) {
      const double end = points[i + 1];
      const double h_a = ray.Altitude(points[i]);
      const double h_b = ray.Altitude(end);
      const double majorant = Majorant(std::min(h_a, h_b), std::max(h_a, h_b), c);
      if (!(majorant > 0.0)) continue;
      for (double t = points[i] + rng.Exponential() / majorant; t < end; t += rng.Exponential() / majorant) {
        if (visit(t, majorant)) return true;
      }
    }
    return false;
  }

  // Delta tracking: a tentative collision is real with probability sigma_t / majorant. True and
  // *t_hit on a real collision, false when the flight leaves the segment.
  bool SampleCollision(const Ray& ray, double t0, double t1, int c, Rng& rng, std::vector<double>& points,
                       double* t_hit) const {
    return Track(ray, t0, t1, c, rng, points, [&](double t, double majorant) {
      if (!(rng.Uniform() * majorant < At(ray.Altitude(t), c).extinction)) return false;
      *t_hit = t;
      return true;
    });
  }

  // Ratio tracking: the product of (1 - sigma_t / majorant) at the tentative collisions is an
  // unbiased transmittance. Once it is below 0.1, each further collision plays Russian roulette
  // (survive with 1/2, weight doubled), which keeps the expectation.
  double RatioTrack(const Ray& ray, double t0, double t1, int c, Rng& rng,
                    std::vector<double>& points) const {
    double transmittance = 1.0;
    const bool killed = Track(ray, t0, t1, c, rng, points, [&](double t, double majorant) {
      transmittance *= 1.0 - At(ray.Altitude(t), c).extinction / majorant;
      if (transmittance >= 0.1) return false;
      if (rng.Uniform() < 0.5) return true;
      transmittance *= 2.0;
      return false;
    });
    return killed ? 0.0 : transmittance;
  }

  // Transmittance from x to the sun, 0 in the planet's shadow.
  double SunTransmittance(const glm::dvec3& x, int c, Rng& rng, std::vector<double>& points) const {
    if (InPlanetShadow(x, sun, tracer.center_, tracer.radius_)) return 0.0;
    const auto top = IntersectSphere(x, sun, tracer.center_, tracer.top_radius_);
    if (!top || !(top->t1 > 0.0)) return 1.0;
    return RatioTrack(Ray(x, sun, tracer.center_, tracer.radius_), std::max(top->t0, 0.0), top->t1, c, rng,
                      points);
  }
};

double PathTracer::TracePath(const Context& context, int c, std::uint64_t stream) const {
  Rng rng(stream);
  thread_local std::vector<double> points;
  const double g = std::clamp(atmosphere_.mie.g, -kMaxAbsG, kMaxAbsG);
  const double albedo = Channel(atmosphere_.planet.ground_albedo, c);
  double radiance = 0.0;
  double weight = 1.0;
  glm::dvec3 origin = context.camera;
  glm::dvec3 direction = context.view;
  for (int order = 1;; ++order) {
    ReferenceIntegrator::Segment segment;
    if (!geometry_.ViewSegment(origin, direction, &segment)) return radiance;
    const Ray ray(segment.origin, direction, center_, radius_);
    double t = 0.0;
    if (context.SampleCollision(ray, segment.t_begin, segment.t_end, c, rng, points, &t)) {
      const glm::dvec3 x = ray.At(t);
      const Context::Coefficients k = context.At(ray.Altitude(t), c);
      const double scattering = k.rayleigh_scattering + k.mie_scattering;
      // Collision estimator with the single-scattering albedo as weight (no absorption sampling).
      weight *= scattering / k.extinction;
      if (!(weight > 0.0)) return radiance;
      // Next-event estimation with the mixture phase: sum_i sigma_s,i P_i / sigma_s.
      const double cos_sun = glm::dot(direction, context.sun);
      const double phase = (k.rayleigh_scattering * RayleighPhase(cos_sun) +
                            k.mie_scattering * MiePhaseValue(atmosphere_.mie, cos_sun)) /
                           scattering;
      radiance += weight * phase * context.SunTransmittance(x, c, rng, points);
      if (order >= options_.max_order) return radiance;
      // Sample the mixture exactly: the constituent by its scattering, then its phase; weight 1.
      double mu = 0.0;
      if (rng.Uniform() * scattering < k.rayleigh_scattering) {
        mu = SampleRayleighCos(rng.Uniform());
      } else if (atmosphere_.mie.phase == MiePhase::kHenyeyGreenstein) {
        mu = SampleHenyeyGreensteinCos(rng.Uniform(), g);
      } else {
        mu = SampleCornetteShanksCos(g, [&] { return rng.Uniform(); });
      }
      direction = AroundAxis(direction, mu, 2.0 * kPi * rng.Uniform());
      origin = x;
    } else if (segment.hits_ground && options_.include_ground && albedo > 0.0) {
      // Lambertian ground: next-event estimate albedo/pi cos E T, then a cosine-weighted bounce
      // (pdf cos/pi, so the weight gains the albedo).
      const glm::dvec3 from_center = ray.At(segment.t_end) - center_;
      const glm::dvec3 normal = glm::normalize(from_center);
      const glm::dvec3 x = center_ + normal * radius_;
      const double cos_sun = glm::dot(normal, context.sun);
      if (cos_sun > 0.0)
        radiance += weight * albedo / kPi * cos_sun * context.SunTransmittance(x, c, rng, points);
      if (order >= options_.max_order) return radiance;
      weight *= albedo;
      const double u = rng.Uniform();
      direction = AroundAxis(normal, std::sqrt(1.0 - u), 2.0 * kPi * rng.Uniform());
      origin = x;
    } else {
      return radiance;
    }
    if (order >= options_.roulette_order) {
      const double survive = std::min(0.95, weight);
      if (!(rng.Uniform() < survive)) return radiance;
      weight /= survive;
    }
  }
}

RadianceEstimate PathTracer::Radiance(const glm::dvec3& camera_km, const glm::dvec3& view_direction,
                                      const glm::dvec3& sun_direction, const Rgb& sun_irradiance,
                                      std::uint64_t direction_index) const {
  const long paths = std::max(options_.paths, 0L);
  const long blocks = (paths + kBlockPaths - 1) / kBlockPaths;
  std::vector<std::array<Moments, 3>> block_moments(static_cast<size_t>(blocks));
  const Context context{*this, camera_km, glm::normalize(view_direction), glm::normalize(sun_direction)};
  const auto run_block = [&](long block) {
    std::array<Moments, 3>& m = block_moments[static_cast<size_t>(block)];
    const long end = std::min(paths, (block + 1) * kBlockPaths);
    for (long p = block * kBlockPaths; p < end; ++p) {
      for (int c = 0; c < 3; ++c) {
        m[c].Add(sun_irradiance[c] == 0.0 ? 0.0
                                          : TracePath(context, c,
                                                      StreamSeed(options_.seed, direction_index,
                                                                 static_cast<std::uint64_t>(p), c)));
      }
    }
  };
  unsigned threads =
      options_.threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : options_.threads;
  threads = static_cast<unsigned>(std::min<long>(threads, std::max(blocks, 1L)));
  if (threads <= 1) {
    for (long b = 0; b < blocks; ++b) run_block(b);
  } else {
    std::atomic<long> next{0};
    std::vector<std::jthread> workers;
    for (unsigned i = 0; i < threads; ++i) {
      workers.emplace_back([&] {
        for (long b = next++; b < blocks; b = next++) run_block(b);
      });
    }
  }  // the jthreads join here

  std::array<Moments, 3> total;
  for (const auto& m : block_moments) {  // in block order: independent of the thread count
    for (int c = 0; c < 3; ++c) total[c].Merge(m[c]);
  }
  RadianceEstimate estimate;
  estimate.paths = paths;
  for (int c = 0; c < 3; ++c) {
    const double n = total[c].n;
    estimate.radiance[c] = total[c].mean * sun_irradiance[c];
    estimate.standard_error[c] = n > 1.0
                                     ? std::sqrt(total[c].m2 / (n - 1.0) / n) * std::abs(sun_irradiance[c])
                                     : std::numeric_limits<double>::infinity();
  }
  return estimate;
}

std::vector<RadianceEstimate> PathTracer::RadianceBatch(const glm::dvec3& camera_km,
                                                        const std::vector<glm::dvec3>& view_directions,
                                                        const glm::dvec3& sun_direction,
                                                        const Rgb& sun_irradiance) const {
  std::vector<RadianceEstimate> estimates;
  estimates.reserve(view_directions.size());
  for (size_t i = 0; i < view_directions.size(); ++i) {
    estimates.push_back(Radiance(camera_km, view_directions[i], sun_direction, sun_irradiance, i));
  }
  return estimates;
}

}  // namespace sky::core
