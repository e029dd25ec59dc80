// Adaptive double-precision single scattering; see reference_integrator.h. The integrals are split
// at every non-smooth or sharply varying feature of the integrand (closest approach to the planet,
// altitudes a few scale heights above the lowest point, the ozone tent's corners, the planet's
// shadow boundary) so that Gauss–Kronrod's error estimate holds on each piece.
#include "renderer/core/reference_integrator.h"

#include <algorithm>
#include <array>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <glm/geometric.hpp>
#include <vector>

#include "renderer/core/geometry.h"

namespace sky::core {
namespace {

// A fixed-size vector that Boost's quadrature can integrate: arithmetic plus abs() as max-norm.
template <int N>
struct Vec {
  std::array<double, N> v{};
  Vec() = default;
  Vec(double x) { v.fill(x); }  // NOLINT: Boost initialises results with `K r = 0`.
  Vec& operator+=(const Vec& o) {
    for (int i = 0; i < N; ++i) v[i] += o.v[i];
    return *this;
  }
  friend Vec operator+(Vec a, const Vec& b) { return a += b; }
  friend Vec operator-(Vec a, const Vec& b) {
    for (int i = 0; i < N; ++i) a.v[i] -= b.v[i];
    return a;
  }
  friend Vec operator-(Vec a) {
    for (double& x : a.v) x = -x;
    return a;
  }
  friend Vec operator*(Vec a, double s) {
    for (double& x : a.v) x *= s;
    return a;
  }
  friend Vec operator*(double s, Vec a) { return a * s; }
  friend double abs(const Vec& a) {
    double m = 0.0;
    for (double x : a.v) m = std::max(m, std::abs(x));
    return m;
  }
};

using Gk = boost::math::quadrature::gauss_kronrod<double, 31>;

// Adaptive bisection around Boost's 31-point Gauss–Kronrod rule, with an absolute error budget
// shared across the pieces of one integral. Boost's own adaptive driver holds every piece to a
// tolerance relative to itself, which never terminates on rounding noise: a kink of the ozone tent
// lies within rounding distance of its break point, and a degenerate integrand (see Refine) never
// settles. A budget relative to the whole integral terminates, and it is what the accuracy of the
// total needs.
template <class K>
struct Estimate {
  K value;
  double error;
  double l1;
};

template <class F>
auto Rule(const F& f, double a, double b) {
  Estimate<decltype(f(0.0))> e{0.0, 0.0, 0.0};
  e.value = Gk::integrate(f, a, b, 0, 0.0, &e.error, &e.l1);
  e.error *= 0.5 * (b - a);  // Boost 1.74 reports the error of the rule on [-1, 1], unscaled
  return e;
}

// Bisects until the error fits the budget, the depth is reached or `*rules_left` applications of
// the rule are spent (a degenerate integrand, e.g. a view ray lying exactly on the shadow
// boundary, flips between lit and shadowed by rounding and would otherwise refine everywhere).
template <class F, class K>
K Refine(const F& f, double a, double b, const Estimate<K>& estimate, double budget, unsigned depth,
         long* rules_left) {
  if (depth == 0 || estimate.error <= budget || *rules_left <= 0) return estimate.value;
  *rules_left -= 2;
  const double mid = 0.5 * (a + b);
  return Refine(f, a, mid, Rule(f, a, mid), 0.5 * budget, depth - 1, rules_left) +
         Refine(f, mid, b, Rule(f, mid, b), 0.5 * budget, depth - 1, rules_left);
}

// The integral of f over consecutive pieces points[i]..points[i+1]; each piece's budget is the
// relative tolerance times the larger of its own L1 norm and its width's share of `scale` (the L1
// norm of the whole integral, estimated from the pieces when not given).
template <class F>
auto IntegratePieces(const F& f, const std::vector<double>& points, const ReferenceOptions& options,
                     double scale = -1.0) {
  using K = decltype(f(0.0));
  K sum = 0.0;
  if (points.size() < 2 || !(points.back() > points.front())) return sum;
  std::vector<Estimate<K>> estimates;
  estimates.reserve(points.size() - 1);
  double total_l1 = 0.0;
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    estimates.push_back(Rule(f, points[i], points[i + 1]));
    total_l1 += estimates.back().l1;
  }
  if (scale < 0.0) scale = total_l1;
  const double width = points.back() - points.front();
  long rules_left = options.max_subdivisions;
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    const double share = scale * (points[i + 1] - points[i]) / width;
    const double budget = options.relative_tolerance * std::max(estimates[i].l1, share);
    sum += Refine(f, points[i], points[i + 1], estimates[i], budget, options.max_depth, &rules_left);
  }
  return sum;
}

// Scale-height multiples above the lowest point of a segment where exponential layers are split.
constexpr double kScaleHeightSplits[] = {0.5, 2.0, 8.0, 32.0};

}  // namespace

ReferenceIntegrator::ReferenceIntegrator(const Atmosphere& atmosphere, ReferenceOptions options)
    : atmosphere_(atmosphere),
      options_(options),
      center_(PlanetCenter(atmosphere.planet.radius_km)),
      radius_(atmosphere.planet.radius_km),
      top_radius_(atmosphere.planet.radius_km + atmosphere.planet.atmosphere_height_km) {}

namespace {

// A ray with what its altitude function needs. Altitude is h0 + dr(t) with
// dr = t (t + 2b) / (r(t) + r0), b = dot(o - c, d): the increment carries full relative precision,
// so densities of a 0.001 km layer stay smooth along the ray instead of picking up the ~1e-12 km
// rounding noise of |o + t d - c| - R at planet scale.
struct Ray {
  Ray(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& center, double radius)
      : origin(o), direction(d), r0(glm::length(o - center)), b(glm::dot(o - center, d)), h0(r0 - radius) {}
  glm::dvec3 origin;
  glm::dvec3 direction;
  double r0;
  double b;
  double h0;
};

double AltitudeAt(const Ray& ray, double t) {
  const double q = t * (t + 2.0 * ray.b);
  return ray.h0 + q / (SafeSqrt(ray.r0 * ray.r0 + q) + ray.r0);
}

// Sorted break points of [t0, t1] (both ends included) at the integrand's features.
std::vector<double> BreakPoints(const Ray& ray, double t0, double t1, const Atmosphere& atmosphere,
                                const glm::dvec3& center, std::initializer_list<double> extra = {}) {
  std::vector<double> points = {t0, t1};
  const auto add = [&](double t) {
    if (t > t0 && t < t1) points.push_back(t);
  };
  const double radius = atmosphere.planet.radius_km;
  const double t_closest = std::clamp(-glm::dot(ray.origin - center, ray.direction), t0, t1);
  add(t_closest);
  const double h_min = std::max(AltitudeAt(ray, t_closest), 0.0);
  std::vector<double> levels = {atmosphere.ozone.peak_altitude_km - atmosphere.ozone.half_width_km,
                                atmosphere.ozone.peak_altitude_km,
                                atmosphere.ozone.peak_altitude_km + atmosphere.ozone.half_width_km};
  for (double k : kScaleHeightSplits) {
    levels.push_back(h_min + k * atmosphere.rayleigh.scale_height_km);
    levels.push_back(h_min + k * atmosphere.mie.scale_height_km);
  }
  for (double level : levels) {
    if (level <= 0.0 || level >= atmosphere.planet.atmosphere_height_km) continue;
    if (const auto hit = IntersectSphere(ray.origin, ray.direction, center, radius + level)) {
      add(hit->t0);
      add(hit->t1);
    }
  }
  for (double t : extra) add(t);
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return points;
}

Vec<3> DensityVec(const Atmosphere& atmosphere, const Ray& ray, double t) {
  const Densities d = DensitiesAt(atmosphere, AltitudeAt(ray, t));
  Vec<3> out;
  out.v = {d.rayleigh, d.mie, d.ozone};
  return out;
}

Densities ToDensities(const Vec<3>& v) { return {v.v[0], v.v[1], v.v[2]}; }

Rgb ExpNegative(const Rgb& x) { return {core::ExpNegative(x.x), core::ExpNegative(x.y), core::ExpNegative(x.z)}; }

}  // namespace

Densities ReferenceIntegrator::DensityIntegral(const glm::dvec3& a, const glm::dvec3& b) const {
  const double length = glm::length(b - a);
  if (!(length > 0.0)) return {0.0, 0.0, 0.0};
  const Ray ray(a, (b - a) / length, center_, radius_);
  const auto f = [&](double t) { return DensityVec(atmosphere_, ray, t); };
  const std::vector<double> points = BreakPoints(ray, 0.0, length, atmosphere_, center_);
  return ToDensities(IntegratePieces(f, points, options_));
}

Rgb ReferenceIntegrator::OpticalDepth(const glm::dvec3& a, const glm::dvec3& b) const {
  return Extinction(atmosphere_, DensityIntegral(a, b));
}

Rgb ReferenceIntegrator::Transmittance(const glm::dvec3& a, const glm::dvec3& b) const {
  return ExpNegative(OpticalDepth(a, b));
}

glm::dvec3 ReferenceIntegrator::ClampAboveGround(const glm::dvec3& position_km) const {
  const glm::dvec3 oc = position_km - center_;
  const double r = glm::length(oc);
  if (r >= radius_) return position_km;
  if (r == 0.0) return glm::dvec3(0.0);  // the centre itself: move to the origin on top
  return center_ + oc * (radius_ / r);
}

Rgb ReferenceIntegrator::TransmittanceToSpace(const glm::dvec3& point, const glm::dvec3& direction) const {
  const glm::dvec3 p = ClampAboveGround(point);
  if (DistanceToGround(p, direction, center_, radius_)) return Rgb(0.0);
  const auto top = IntersectSphere(p, direction, center_, top_radius_);
  if (!top || top->t1 <= 0.0) return Rgb(1.0);
  return Transmittance(p + std::max(top->t0, 0.0) * direction, p + top->t1 * direction);
}

bool ReferenceIntegrator::ViewSegment(const glm::dvec3& camera_km, const glm::dvec3& view_direction,
                                      Segment* segment) const {
  const glm::dvec3 origin = ClampAboveGround(camera_km);
  const auto top = IntersectSphere(origin, view_direction, center_, top_radius_);
  if (!top || top->t1 <= 0.0) return false;
  double t_begin = std::max(top->t0, 0.0);
  double t_end = top->t1;
  bool hits_ground = false;
  if (const auto ground = DistanceToGround(origin, view_direction, center_, radius_); ground && *ground < t_end) {
    t_end = *ground;
    hits_ground = true;
  }
  if (!(t_end > t_begin)) return false;
  *segment = {origin, t_begin, t_end, hits_ground};
  return true;
}

Rgb ReferenceIntegrator::SingleScattering(const glm::dvec3& camera_km, const glm::dvec3& view_direction,
                                          const glm::dvec3& sun_direction, const Rgb& sun_irradiance,
                                          double max_distance_km, const SunOccluder* occluder) const {
  Segment segment;
  if (!ViewSegment(camera_km, view_direction, &segment)) return Rgb(0.0);
  if (max_distance_km < segment.t_end) {
    segment.t_end = max_distance_km;
    if (!(segment.t_end > segment.t_begin)) return Rgb(0.0);
  }
  const Ray ray(segment.origin, view_direction, center_, radius_);

  const double cos_theta = glm::dot(view_direction, sun_direction);
  const Rgb rayleigh = atmosphere_.rayleigh.scattering_per_km * RayleighPhase(cos_theta);
  const Rgb mie = atmosphere_.mie.scattering_per_km * MiePhaseValue(atmosphere_.mie, cos_theta);

  double shadow_t[2] = {0.0, 0.0};
  const int shadow_count = ShadowBoundaryCrossings(ray.origin, ray.direction, sun_direction, center_, radius_, shadow_t);
  std::vector<double> points =
      BreakPoints(ray, segment.t_begin, segment.t_end, atmosphere_, center_,
                  {shadow_count > 0 ? shadow_t[0] : -1.0, shadow_count > 1 ? shadow_t[1] : -1.0});
  // The occluder's shadow: where its visibility changes along the ray (sampled below its top, each change
  // bisected to 1e-9 km) are break points too, and each piece is lit or dark as its midpoint.
  std::vector<bool> piece_hidden;
  if (occluder != nullptr && occluder->hides_sun) {
    const double top = radius_ + occluder->top_altitude_km;
    const auto hidden = [&](double t) {
      const glm::dvec3 x = ray.origin + t * ray.direction;
      return glm::length(x - center_) < top && occluder->hides_sun(x);
    };
    const double t0 = segment.t_begin;
    const double t1 = segment.t_end;
    const int steps = std::max(1, static_cast<int>(std::ceil((t1 - t0) / occluder->step_km)));
    bool previous = hidden(t0);
    double t_previous = t0;
    std::vector<double> changes;
    for (int k = 1; k <= steps; ++k) {
      const double t = k == steps ? t1 : t0 + (t1 - t0) * k / steps;
      const bool now = hidden(t);
      if (now != previous) {
        double lo = t_previous;
        double hi = t;
        while (hi - lo > 1e-9) {
          const double mid = 0.5 * (lo + hi);
          (hidden(mid) == previous ? lo : hi) = mid;
        }
        changes.push_back(0.5 * (lo + hi));
      }
      previous = now;
      t_previous = t;
    }
    points.insert(points.end(), changes.begin(), changes.end());
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
    for (std::size_t i = 0; i + 1 < points.size(); ++i) piece_hidden.push_back(hidden(0.5 * (points[i] + points[i + 1])));
  }

  // Integrated densities from t_begin to each break point, and their total (the scale of every
  // partial view-path integral below).
  const auto density = [&](double t) { return DensityVec(atmosphere_, ray, t); };
  std::vector<Vec<3>> depth_at(points.size(), Vec<3>(0.0));
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    depth_at[i + 1] = depth_at[i] + IntegratePieces(density, {points[i], points[i + 1]}, options_);
  }
  const double depth_scale = abs(depth_at.back());

  const auto integrand = [&](double t) -> Vec<3> {
    const glm::dvec3 x = ray.origin + t * ray.direction;
    if (InPlanetShadow(x, sun_direction, center_, radius_)) return 0.0;
    // The piece holding t: view depth = depth at its start + the integral from there to t.
    const size_t i = std::min<size_t>(std::upper_bound(points.begin(), points.end(), t) - points.begin(),
                                      points.size() - 1) - 1;
    if (!piece_hidden.empty() && piece_hidden[i]) return 0.0;
    const Vec<3> to_x = depth_at[i] + IntegratePieces(density, {points[i], t}, options_, depth_scale);
    const auto top = IntersectSphere(x, sun_direction, center_, top_radius_);
    const Densities to_sun =
        top ? DensityIntegral(x, x + std::max(top->t1, 0.0) * sun_direction) : Densities{0.0, 0.0, 0.0};
    const Densities local = ToDensities(density(t));
    const Rgb transmittance =
        ExpNegative(Extinction(atmosphere_, ToDensities(to_x)) + Extinction(atmosphere_, to_sun));
    const Rgb value = (rayleigh * local.rayleigh + mie * local.mie) * transmittance;
    Vec<3> out;
    out.v = {value.x, value.y, value.z};
    return out;
  };
  const Vec<3> radiance = IntegratePieces(integrand, points, options_);
  return Rgb(radiance.v[0], radiance.v[1], radiance.v[2]) * sun_irradiance;
}

}  // namespace sky::core
