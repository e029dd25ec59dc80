// Stiff and extreme atmospheres and cameras: the reference stays finite and non-negative.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "renderer/core/geometry.h"
#include "renderer/core/reference_integrator.h"

namespace sky::core {
namespace {

struct Case {
  std::string name;
  Atmosphere atmosphere;
  glm::dvec3 camera_km;
};

std::vector<Case> Cases() {
  std::vector<Case> cases;
  const auto add = [&](std::string name, auto edit, glm::dvec3 camera = {0, 1, 0}) {
    Atmosphere a;
    edit(a);
    cases.push_back({std::move(name), a, camera});
  };
  add("scale_height_0.001km", [](Atmosphere& a) { a.rayleigh.scale_height_km = a.mie.scale_height_km = 0.001; });
  add("coefficients_10_per_km", [](Atmosphere& a) {
    a.rayleigh.scattering_per_km = a.mie.scattering_per_km = a.mie.absorption_per_km = Rgb(10.0);
    a.ozone.absorption_per_km = Rgb(10.0);
  });
  add("g_+0.999_cornette_shanks", [](Atmosphere& a) { a.mie.g = 0.999; });
  add("g_-0.999_henyey_greenstein", [](Atmosphere& a) {
    a.mie.g = -0.999;
    a.mie.phase = MiePhase::kHenyeyGreenstein;
  });
  add("camera_on_ground", [](Atmosphere&) {}, {0, 0, 0});
  add("camera_below_ground", [](Atmosphere&) {}, {0, -2, 0});
  add("camera_at_10000km", [](Atmosphere&) {}, {0, 10000, 0});
  add("planet_1km_atmosphere_0.1km", [](Atmosphere& a) {
    a.planet.radius_km = 1.0;
    a.planet.atmosphere_height_km = 0.1;
    a.rayleigh.scale_height_km = 0.01;
    a.mie.scale_height_km = 0.002;
    a.ozone.peak_altitude_km = 0.05;
    a.ozone.half_width_km = 0.02;
  }, {0, 0.01, 0});
  add("planet_1e6km", [](Atmosphere& a) { a.planet.radius_km = 1e6; });
  return cases;
}

class Extreme : public ::testing::TestWithParam<Case> {};

void ExpectFiniteNonNegative(const Rgb& v, const std::string& where) {
  for (int c = 0; c < 3; ++c) {
    EXPECT_TRUE(std::isfinite(v[c])) << where;
    EXPECT_GE(v[c], 0.0) << where;
  }
}

TEST_P(Extreme, RadianceAndTransmittanceStayFiniteAndNonNegative) {
  const Case& c = GetParam();
  const ReferenceIntegrator ref(c.atmosphere);
  const double r = c.atmosphere.planet.radius_km;
  const double top = r + c.atmosphere.planet.atmosphere_height_km;
  // Below-horizon views include the limb seen from the camera (tangent to the top and the ground).
  const double altitude = std::max(c.camera_km.y, 0.0);
  std::vector<double> elevations = {90.0, 30.0, 5.0, 0.5, 0.0, -0.5, -5.0, -60.0, -90.0};
  if (altitude + r > top) {
    elevations.push_back(-Degrees(std::acos(top / (r + altitude))) + 1e-6);
    elevations.push_back(-Degrees(std::acos(r / (r + altitude))) + 1e-6);
    elevations.push_back(-Degrees(std::acos(r / (r + altitude))) - 1e-6);
  }
  for (double sun_elevation : {60.0, 0.0, -4.0}) {
    for (double sun_azimuth : {0.0, 90.0}) {
      const glm::dvec3 sun = DirectionFromAngles(sun_elevation, sun_azimuth);
      for (double elevation : elevations) {
        for (double azimuth : {0.0, 180.0}) {
          const glm::dvec3 view = DirectionFromAngles(elevation, azimuth);
          const std::string where = c.name + " sun " + std::to_string(sun_elevation) + "/" +
                                    std::to_string(sun_azimuth) + " view " + std::to_string(elevation) + "/" +
                                    std::to_string(azimuth);
          ExpectFiniteNonNegative(ref.SingleScattering(c.camera_km, view, sun, Rgb(1e5)), where);
          const Rgb t = ref.TransmittanceToSpace(c.camera_km, view);
          ExpectFiniteNonNegative(t, where);
          for (int k = 0; k < 3; ++k) EXPECT_LE(t[k], 1.0) << where;
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, Extreme, ::testing::ValuesIn(Cases()),
                         [](const auto& info) {
                           std::string name = info.param.name;
                           for (char& ch : name) {
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           }
                           return name;
                         });

TEST(Extreme, GrazingRayTangentToThePlanet) {
  const Atmosphere earth;
  const ReferenceIntegrator ref(earth);
  const double r = earth.planet.radius_km;
  const glm::dvec3 camera{0, 20, 0};
  const double dip = Degrees(std::acos(r / (r + 20.0)));
  const glm::dvec3 sun = DirectionFromAngles(5, 0);
  for (double delta : {-1e-3, -1e-7, 0.0, 1e-7, 1e-3}) {
    const Rgb l = ref.SingleScattering(camera, DirectionFromAngles(-dip + delta, 0), sun, Rgb(1));
    ExpectFiniteNonNegative(l, "grazing " + std::to_string(delta));
    // Above the tangent the ray crosses the whole limb: lit and bright.
    if (delta > 0.0) {
      EXPECT_GT(l.g, 0.0);
    }
  }
}

TEST(Extreme, CameraBelowGroundIsClampedOntoIt) {
  const ReferenceIntegrator ref{Atmosphere{}};
  const glm::dvec3 sun = DirectionFromAngles(20, 0), view = DirectionFromAngles(10, 30);
  const Rgb below = ref.SingleScattering({0, -5, 0}, view, sun, Rgb(1));
  const Rgb on = ref.SingleScattering({0, 0, 0}, view, sun, Rgb(1));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(below[c], on[c], 1e-9 * on[c]);
}

TEST(Extreme, StiffLayerKeepsItsColumnIntegral) {
  // H = 0.001 km: the zenith optical depth is still beta * H (the layer is not missed by the quadrature).
  Atmosphere a;
  a.rayleigh.scale_height_km = 0.001;
  const ReferenceIntegrator ref(a);
  EXPECT_NEAR(ref.DensityIntegral({0, 0, 0}, {0, 100, 0}).rayleigh, 0.001, 1e-12);
  // Horizontal: the Chapman grazing column sqrt(pi R H / 2) * H / H = sqrt(pi R H / 2).
  const double r = a.planet.radius_km;
  const double column = ref.DensityIntegral({0, 0, 0}, {std::sqrt(200.0 * r), 0, 0}).rayleigh;
  EXPECT_NEAR(column, std::sqrt(kPi * r * 0.001 / 2.0), 1e-3 * column);
}

}  // namespace
}  // namespace sky::core
