// The sky's irradiance on a horizontal surface in double (renderer/core/sky_irradiance.h).
#include "renderer/core/sky_irradiance.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "renderer/core/atmosphere.h"
#include "renderer/core/geometry.h"

namespace sky::core {
namespace {

// Gauss–Legendre nodes and weights on [-1, 1] (Newton on P_n from the Chebyshev guess).
struct GaussRule {
  std::vector<double> x;
  std::vector<double> w;
};

const GaussRule& Legendre(int n) {
  static std::mutex mutex;
  static std::vector<std::unique_ptr<GaussRule>> rules(65);
  n = std::clamp(n, 1, 64);
  const std::lock_guard<std::mutex> lock(mutex);
  if (!rules[n]) {
    auto rule = std::make_unique<GaussRule>();
    for (int i = 0; i < n; ++i) {
      double x = std::cos(kPi * (i + 0.75) / (n + 0.5));
      double derivative = 1.0;
      for (int iteration = 0; iteration < 100; ++iteration) {
        double p0 = 1.0;
        double p1 = x;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        derivative = n * (x * p1 - p0) / (x * x - 1.0);
        const double step = p1 / derivative;
        x -= step;
        if (std::abs(step) < 1e-15) break;
      }
      rule->x.push_back(x);
      rule->w.push_back(2.0 / ((1.0 - x * x) * derivative * derivative));
    }
    rules[n] = std::move(rule);
  }
  return *rules[n];
}

// sum_i w_i f(x_i) over [a, b] with the n-point rule in a variable u whose nodes crowd at the ends marked
// (x = a + (b - a) w(u): w = (1 - cos(pi u)) / 2 at both, 1 - cos(pi u / 2) at a, sin(pi u / 2) at b), so
// an integrand that behaves as sqrt(x - a) or sqrt(b - x) there (the visible arc around the sun where it
// just fills the circle, or just vanishes) becomes smooth in u.
template <class F>
auto IntegrateCrowded(const F& f, double a, double b, int n, bool crowd_a, bool crowd_b) {
  const GaussRule& rule = Legendre(n);
  decltype(f(a)) sum{};
  const double q = 0.5 * kPi;
  for (std::size_t i = 0; i < rule.x.size(); ++i) {
    const double u = 0.5 * (rule.x[i] + 1.0);
    double w = u;
    double dw = 1.0;
    if (crowd_a && crowd_b) {
      w = 0.5 * (1.0 - std::cos(kPi * u));
      dw = q * std::sin(kPi * u);
    } else if (crowd_a) {
      w = 1.0 - std::cos(q * u);
      dw = q * std::sin(q * u);
    } else if (crowd_b) {
      w = std::sin(q * u);
      dw = q * std::cos(q * u);
    }
    sum += rule.w[i] * 0.5 * (b - a) * dw * f(a + (b - a) * w);
  }
  return sum;
}

// sum_i w_i f(x_i) over [a, b] with the n-point rule.
template <class F>
auto Integrate(const F& f, double a, double b, int n) {
  const GaussRule& rule = Legendre(n);
  const double half = 0.5 * (b - a);
  decltype(f(a)) sum{};
  for (std::size_t i = 0; i < rule.x.size(); ++i) sum += rule.w[i] * f(a + half * (rule.x[i] + 1.0));
  return sum * half;
}

// Multiples of the scale heights above a ray's lowest point where its pieces end (as the reference's).
constexpr double kScaleHeightSplits[] = {0.25, 1.0, 3.0, 8.0, 20.0};

// The pieces [t_i, t_i+1] of the ray p + t d (p relative to the planet's centre, |d| = 1) from t0 to t1:
// its perigee, the altitudes where densities change, and `extra` points.
std::vector<double> Pieces(const Atmosphere& atmosphere, const glm::dvec3& p, const glm::dvec3& d, double t0,
                           double t1, std::initializer_list<double> extra = {}) {
  std::vector<double> points = {t0, t1};
  const auto add = [&](double t) {
    if (t > t0 && t < t1) points.push_back(t);
  };
  const double radius = atmosphere.planet.radius_km;
  const double perigee = std::clamp(-glm::dot(p, d), t0, t1);
  add(perigee);
  const double lowest = std::max(glm::length(p + perigee * d) - radius, 0.0);
  std::vector<double> levels = {atmosphere.ozone.peak_altitude_km - atmosphere.ozone.half_width_km,
                                atmosphere.ozone.peak_altitude_km,
                                atmosphere.ozone.peak_altitude_km + atmosphere.ozone.half_width_km};
  for (double k : kScaleHeightSplits) {
    levels.push_back(lowest + k * atmosphere.rayleigh.scale_height_km);
    levels.push_back(lowest + k * atmosphere.mie.scale_height_km);
  }
  for (double level : levels) {
    if (level <= 0.0 || level >= atmosphere.planet.atmosphere_height_km) continue;
    if (const auto hit = IntersectSphere(p, d, glm::dvec3(0.0), radius + level)) {
      add(hit->t0);
      add(hit->t1);
    }
  }
  for (double t : extra) add(t);
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return points;
}

double Altitude(const Atmosphere& atmosphere, const glm::dvec3& x) {
  return glm::length(x) - atmosphere.planet.radius_km;
}

Rgb ExtinctionAt(const Atmosphere& atmosphere, const glm::dvec3& x) {
  return Extinction(atmosphere, DensitiesAt(atmosphere, std::max(Altitude(atmosphere, x), 0.0)));
}

// Optical depth from x toward the sun to the top of the atmosphere; infinite when the planet blocks it.
Rgb OpticalDepthToSun(const Atmosphere& atmosphere, const glm::dvec3& x, const glm::dvec3& sun, int n) {
  const glm::dvec3 center(0.0);
  if (InPlanetShadow(x, sun, center, atmosphere.planet.radius_km)) return Rgb(1e300);
  const auto top = IntersectSphere(x, sun, center, atmosphere.planet.radius_km + atmosphere.planet.atmosphere_height_km);
  if (!top || top->t1 <= 0.0) return Rgb(0.0);
  const std::vector<double> points = Pieces(atmosphere, x, sun, std::max(top->t0, 0.0), top->t1);
  Rgb depth(0.0);
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    depth += Integrate([&](double t) { return ExtinctionAt(atmosphere, x + t * sun); }, points[i], points[i + 1], n);
  }
  return depth;
}

Rgb Exp(const Rgb& minus) { return {ExpNegative(minus.x), ExpNegative(minus.y), ExpNegative(minus.z)}; }

// Single-scattered radiance (per unit sun irradiance) reaching p (relative to the centre) from direction d,
// for a ray that leaves the atmosphere without meeting the ground.
Rgb RayRadiance(const Atmosphere& atmosphere, const glm::dvec3& p, const glm::dvec3& d, const glm::dvec3& sun,
                int n) {
  const glm::dvec3 center(0.0);
  const double radius = atmosphere.planet.radius_km;
  const auto top = IntersectSphere(p, d, center, radius + atmosphere.planet.atmosphere_height_km);
  if (!top || top->t1 <= 0.0) return Rgb(0.0);
  const double t_begin = std::max(top->t0, 0.0);
  double t_end = top->t1;
  if (const auto ground = DistanceToGround(p, d, center, radius)) t_end = std::min(t_end, *ground);
  if (!(t_end > t_begin)) return Rgb(0.0);
  double shadow[2] = {-1.0, -1.0};
  ShadowBoundaryCrossings(p, d, sun, center, radius, shadow);
  const std::vector<double> points = Pieces(atmosphere, p, d, t_begin, t_end, {shadow[0], shadow[1]});
  const double cos_theta = glm::dot(d, sun);
  const Rgb rayleigh = atmosphere.rayleigh.scattering_per_km * RayleighPhase(cos_theta);
  const Rgb mie = atmosphere.mie.scattering_per_km * MiePhaseValue(atmosphere.mie, cos_theta);
  const auto extinction = [&](double t) { return ExtinctionAt(atmosphere, p + t * d); };
  Rgb depth_before(0.0);  // optical depth from t_begin to the current piece
  Rgb radiance(0.0);
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const double a = points[i];
    const double b = points[i + 1];
    radiance += Integrate(
        [&](double t) {
          const glm::dvec3 x = p + t * d;
          const Densities local = DensitiesAt(atmosphere, std::max(Altitude(atmosphere, x), 0.0));
          const Rgb view = depth_before + Integrate(extinction, a, t, n);
          return (rayleigh * local.rayleigh + mie * local.mie) * Exp(view + OpticalDepthToSun(atmosphere, x, sun, n));
        },
        a, b, n);
    depth_before += Integrate(extinction, a, b, n);
  }
  return radiance;
}

}  // namespace

// The sphere's hemisphere above a horizontal surface, in the frame of the sun s (unit, cos zenith mu_s):
// d = cos(gamma) s + sin(gamma) (cos(psi) e1 + sin(psi) e2), e1 in the plane of s and the zenith. Then
// cos(theta) = cos(gamma) mu_s + sin(gamma) cos(psi) sin_s, so the circle at gamma is visible for
// |psi| < psi_max(gamma); E = int sin(gamma) 2 int_0^psi_max cos(theta) L(d) dpsi dgamma. The circle is all
// visible where cos(gamma + theta_s) >= 0, not at all where cos(gamma - theta_s) <= 0: psi_max has
// square-root kinks at gamma = |90 deg - theta_s|, 270 deg - theta_s and theta_s +- 90 deg, where pieces end
// (their points crowd at both ends, IntegrateCrowded), and the Mie peak's pieces crowd near gamma = 0.
Rgb HemisphereIrradiance(double mu_s, int points, const std::function<Rgb(const glm::dvec3&)>& radiance) {
  const glm::dvec3 up(0.0, 1.0, 0.0);
  mu_s = std::clamp(mu_s, -1.0, 1.0);
  const double sin_s = std::sqrt(std::max(0.0, 1.0 - mu_s * mu_s));
  const glm::dvec3 sun(sin_s, mu_s, 0.0);
  const glm::dvec3 e1 = sin_s > 1e-12 ? glm::dvec3(-mu_s, sin_s, 0.0) : glm::dvec3(1.0, 0.0, 0.0);
  const glm::dvec3 e2(0.0, 0.0, 1.0);
  const double theta_s = std::acos(mu_s);
  const double half_pi = 0.5 * kPi;
  const double first = std::max(0.0, theta_s - half_pi);
  const double last = std::min(kPi, theta_s + half_pi);
  std::vector<double> edges = {first, last};
  const double kinks[] = {first, last, std::abs(half_pi - theta_s), 3.0 * half_pi - theta_s};
  for (double edge : {0.02, 0.08, 0.25, 0.7, 1.6, kinks[2], kinks[3]}) {
    if (edge > first && edge < last) edges.push_back(edge);
  }
  const auto is_kink = [&](double gamma) {
    return (gamma == first && first > 0.0) || (gamma == last && last < kPi) || gamma == kinks[2] || gamma == kinks[3];
  };
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  const double e1_up = glm::dot(e1, up);
  const auto circle = [&](double gamma) -> Rgb {
    const double cos_g = std::cos(gamma);
    const double sin_g = std::sin(gamma);
    double psi_max;
    if (std::cos(gamma + theta_s) >= 0.0) {
      psi_max = kPi;
    } else if (sin_g * e1_up < 1e-15) {
      psi_max = cos_g * mu_s > 0.0 ? kPi : 0.0;
    } else {
      psi_max = std::acos(std::clamp(-cos_g * mu_s / (sin_g * e1_up), -1.0, 1.0));
    }
    if (!(psi_max > 0.0)) return Rgb(0.0);
    const auto along = [&](double psi) -> Rgb {
      const glm::dvec3 d = cos_g * sun + sin_g * (std::cos(psi) * e1 + std::sin(psi) * e2);
      const double cos_theta = glm::dot(d, up);
      if (!(cos_theta > 0.0)) return Rgb(0.0);
      return radiance(glm::normalize(d)) * cos_theta;
    };
    return 2.0 * sin_g * Integrate(along, 0.0, psi_max, points);
  };
  Rgb total(0.0);
  for (std::size_t k = 0; k + 1 < edges.size(); ++k) {
    total += IntegrateCrowded(circle, edges[k], edges[k + 1], points, is_kink(edges[k]), is_kink(edges[k + 1]));
  }
  return total;
}

double SkyIrradianceTop(double atmosphere_height_km) { return std::min(atmosphere_height_km, kSkyIrradianceTopKm); }

glm::dvec2 SkyIrradianceUnit(double altitude_km, double mu_s, double atmosphere_height_km) {
  const double x = std::clamp(0.5 * (mu_s + 1.0), 0.0, 1.0);
  const double top = SkyIrradianceTop(atmosphere_height_km);
  const double y = top > 0.0 ? std::sqrt(std::clamp(altitude_km / top, 0.0, 1.0)) : 0.0;
  return {x, y};
}

int SkyIrradianceRowsRead(double highest_km, double atmosphere_height_km, int rows) {
  if (rows <= 1) return std::max(rows, 0);
  const double y = SkyIrradianceUnit(std::max(highest_km, 0.0), 0.0, atmosphere_height_km).y;
  const double row = std::ceil((rows - 1) * y);
  return static_cast<int>(std::min(row + 2.0, static_cast<double>(rows)));
}

SkyIrradianceColumns SkyIrradianceColumnsRead(const glm::dvec3& camera_from_center, const glm::dvec3& sun,
                                              double radius_km, double highest_km, int columns) {
  const double r = glm::length(camera_from_center);
  const double sun_length = glm::length(sun);
  if (columns < 2 || !(r > 0.0) || !(sun_length > 0.0) || !(radius_km > 0.0)) return {0, std::max(columns, 0)};
  const double reach = std::acos(std::clamp(radius_km / r, 0.0, 1.0)) +
                       std::acos(std::clamp(radius_km / (radius_km + std::max(highest_km, 0.0)), 0.0, 1.0));
  const double zenith = std::acos(std::clamp(glm::dot(camera_from_center / r, sun / sun_length), -1.0, 1.0));
  const double mu_low = std::cos(std::min(zenith + reach, kPi));
  const double mu_high = std::cos(std::max(zenith - reach, 0.0));
  const double n = columns - 1;
  const int first = std::max(static_cast<int>(std::floor((0.5 * mu_low + 0.5) * n)) - 1, 0);
  const int last = std::min(static_cast<int>(std::ceil((0.5 * mu_high + 0.5) * n)) + 1, columns - 1);
  return {first, last - first + 1};
}

Rgb SkySingleScatteringIrradiance(const Atmosphere& atmosphere, double altitude_km, double mu_s,
                                  SkyIrradianceQuadrature quadrature) {
  const glm::dvec3 p(0.0, atmosphere.planet.radius_km + std::max(altitude_km, 0.0), 0.0);
  const double sin_s = std::sqrt(std::max(0.0, 1.0 - mu_s * mu_s));
  const glm::dvec3 sun(sin_s, std::clamp(mu_s, -1.0, 1.0), 0.0);
  return HemisphereIrradiance(mu_s, quadrature.angle_points, [&](const glm::dvec3& d) {
    return RayRadiance(atmosphere, p, d, sun, quadrature.ray_points);
  });
}

Rgb SkySingleScatteringIrradiance(const ReferenceIntegrator& reference, double altitude_km, double mu_s,
                                  SkyIrradianceQuadrature quadrature) {
  // The reference's frame: the origin on top of the planet, its centre below.
  const glm::dvec3 p(0.0, std::max(altitude_km, 0.0), 0.0);
  const double sin_s = std::sqrt(std::max(0.0, 1.0 - mu_s * mu_s));
  const glm::dvec3 sun(sin_s, std::clamp(mu_s, -1.0, 1.0), 0.0);
  return HemisphereIrradiance(mu_s, quadrature.angle_points, [&](const glm::dvec3& d) {
    return reference.SingleScattering(p, d, sun, Rgb(1.0));
  });
}

SkyIrradianceTable::SkyIrradianceTable(const Atmosphere& atmosphere, int columns, int rows)
    : atmosphere_(atmosphere),
      columns_(std::max(columns, 2)),
      rows_(std::max(rows, 2)),
      nodes_(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_)) {}

double SkyIrradianceTable::NodeAltitude(int row) const {
  const double u = static_cast<double>(row) / (rows_ - 1);
  return SkyIrradianceTop(atmosphere_.planet.atmosphere_height_km) * u * u;
}

double SkyIrradianceTable::NodeMu(int column) const { return -1.0 + 2.0 * column / (columns_ - 1); }

Rgb SkyIrradianceTable::Node(int column, int row) const {
  column = std::clamp(column, 0, columns_ - 1);
  row = std::clamp(row, 0, rows_ - 1);
  const std::size_t index = static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) + column;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (nodes_[index]) return *nodes_[index];
  }
  // Computed outside the lock (another thread may compute the same node: the value is the same).
  const Rgb value = SkySingleScatteringIrradiance(atmosphere_, NodeAltitude(row), NodeMu(column));
  const std::lock_guard<std::mutex> lock(mutex_);
  nodes_[index] = value;
  return value;
}

Rgb SkyIrradianceTable::At(double altitude_km, double mu_s) const {
  const glm::dvec2 unit = SkyIrradianceUnit(altitude_km, mu_s, atmosphere_.planet.atmosphere_height_km);
  const double x = unit.x * (columns_ - 1);
  const double y = unit.y * (rows_ - 1);
  const int i = std::min(static_cast<int>(x), columns_ - 2);
  const int j = std::min(static_cast<int>(y), rows_ - 2);
  const double fx = x - i;
  const double fy = y - j;
  // Only the nodes with a non-zero weight are computed.
  const auto weighted = [&](int ci, int rj, double w) { return w > 0.0 ? Node(ci, rj) * w : Rgb(0.0); };
  return weighted(i, j, (1.0 - fx) * (1.0 - fy)) + weighted(i + 1, j, fx * (1.0 - fy)) +
         weighted(i, j + 1, (1.0 - fx) * fy) + weighted(i + 1, j + 1, fx * fy);
}

std::shared_ptr<const SkyIrradianceTable> SharedSkyIrradianceTable(const Atmosphere& atmosphere) {
  static std::mutex mutex;
  static std::vector<std::shared_ptr<const SkyIrradianceTable>> recent;
  const std::lock_guard<std::mutex> lock(mutex);
  for (auto it = recent.begin(); it != recent.end(); ++it) {
    if ((*it)->atmosphere() == atmosphere) {
      std::shared_ptr<const SkyIrradianceTable> table = *it;
      recent.erase(it);
      recent.insert(recent.begin(), table);
      return table;
    }
  }
  recent.insert(recent.begin(), std::make_shared<SkyIrradianceTable>(atmosphere));
  if (recent.size() > 8) recent.pop_back();
  return recent.front();
}

}  // namespace sky::core
