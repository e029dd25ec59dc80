// The stability suite (app/analysis/stability_suite.h) without a GL context: the status of a measured case
// at and around its bounds, and that each case's scene is the extreme its name and docs/cli.md promise.
#include "app/analysis/stability_suite.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <set>

#include <glm/geometric.hpp>

#include "renderer/core/geometry.h"
#include "renderer/sky_params.h"

namespace sky::app {
namespace {

std::map<std::string, StabilityCase> SuiteByName() {
  std::map<std::string, StabilityCase> cases;
  for (StabilityCase& stability_case : StabilitySuite()) {
    const std::string name = stability_case.name;
    EXPECT_TRUE(cases.emplace(name, std::move(stability_case)).second) << "two cases named " << name;
  }
  return cases;
}

StabilityCase WithBounds(double max_rmse, double limitation_rmse) {
  StabilityCase stability_case;
  stability_case.max_rmse = max_rmse;
  stability_case.limitation_rmse = limitation_rmse;
  return stability_case;
}

// The centre of the camera's view (an odd image size has a pixel on it).
glm::dvec3 ViewCentre(const core::Camera& camera) { return render::PerspectiveDirection(camera, 1, 1, 3, 3); }

double AngleDeg(const glm::dvec3& a, const glm::dvec3& b) {
  return core::Degrees(std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0)));
}

TEST(StabilityStatus, OkUpToTheUsualBoundInclusive) {
  const StabilityCase bounded = WithBounds(0.05, 0.3);
  EXPECT_EQ(StabilityStatus(bounded, 0.0, 0), "ok");
  EXPECT_EQ(StabilityStatus(bounded, 0.05, 0), "ok");
  EXPECT_EQ(StabilityStatus(bounded, std::nextafter(0.05, 1.0), 0), "limitation");
}

TEST(StabilityStatus, LimitationUpToItsBoundThenFailed) {
  const StabilityCase bounded = WithBounds(0.05, 0.3);
  EXPECT_EQ(StabilityStatus(bounded, 0.2, 0), "limitation");
  EXPECT_EQ(StabilityStatus(bounded, 0.3, 0), "limitation");
  EXPECT_EQ(StabilityStatus(bounded, std::nextafter(0.3, 1.0), 0), "failed");
}

TEST(StabilityStatus, WithoutALimitationAboveTheUsualBoundFails) {
  const StabilityCase plain = WithBounds(0.05, 0.0);
  EXPECT_EQ(StabilityStatus(plain, 0.04, 0), "ok");
  EXPECT_EQ(StabilityStatus(plain, 0.06, 0), "failed");
}

TEST(StabilityStatus, ANonFinitePixelOrErrorFailsWhateverTheError) {
  const StabilityCase bounded = WithBounds(0.05, 0.3);
  EXPECT_EQ(StabilityStatus(bounded, 0.0, 1), "failed");
  EXPECT_EQ(StabilityStatus(bounded, std::numeric_limits<double>::quiet_NaN(), 0), "failed");
  EXPECT_EQ(StabilityStatus(bounded, std::numeric_limits<double>::infinity(), 0), "failed");
}

TEST(StabilitySuite, NamedCasesWithMeaningfulBounds) {
  const std::vector<StabilityCase> suite = StabilitySuite();
  // docs/cli.md lists 17 cases: two g = 0.999 views, three suns, two suns of extreme brightness, ...
  EXPECT_EQ(suite.size(), 17u);
  EXPECT_EQ(SuiteByName().size(), suite.size());
  for (const StabilityCase& stability_case : suite) {
    EXPECT_FALSE(stability_case.description.empty()) << stability_case.name;
    EXPECT_GT(stability_case.max_rmse, 0.0) << stability_case.name;
    // A limitation's bound is above the usual level, or there is none.
    EXPECT_TRUE(stability_case.limitation_rmse == 0.0 ||
                stability_case.limitation_rmse > stability_case.max_rmse)
        << stability_case.name;
    // The reference leaves the sun disk out; only the terrain case draws terrain.
    EXPECT_FALSE(stability_case.scene.sun.show_disk) << stability_case.name;
    EXPECT_EQ(stability_case.scene.terrain.enabled, stability_case.name == "camera-inside-terrain")
        << stability_case.name;
  }
}

TEST(StabilitySuite, EachSceneIsTheExtremeItNames) {
  std::map<std::string, StabilityCase> cases = SuiteByName();
  const core::Scene defaults;
  for (const char* name : {"scale-height-1m", "dense-haze", "g-0.999-toward-sun", "g-0.999-away",
                           "sun-horizon", "sun-6deg", "sun-18deg", "camera-on-ground",
                           "camera-inside-terrain", "camera-top-of-atmosphere", "camera-far-in-space",
                           "grazing-ray", "planet-1km", "planet-1e6km", "vacuum", "bright-sun", "dim-sun"}) {
    ASSERT_EQ(cases.count(name), 1u) << name;
  }
  const core::Atmosphere& thin = cases["scale-height-1m"].scene.atmosphere;
  EXPECT_EQ(thin.rayleigh.scale_height_km, 0.001);
  EXPECT_EQ(thin.mie.scale_height_km, 0.001);

  // Dense haze: the Mie optical depth of a horizontal ray from the ground above 100. For an exponential
  // layer of scale height H on a planet of radius R >> H it is beta sqrt(pi R H / 2) (Chapman's grazing
  // incidence), in each channel.
  const core::Scene& haze = cases["dense-haze"].scene;
  const double chapman_km =
      std::sqrt(0.5 * core::kPi * haze.atmosphere.planet.radius_km * haze.atmosphere.mie.scale_height_km);
  for (int c = 0; c < 3; ++c) EXPECT_GT(haze.atmosphere.mie.scattering_per_km[c] * chapman_km, 100.0) << c;

  for (const char* name : {"g-0.999-toward-sun", "g-0.999-away"})
    EXPECT_EQ(cases[name].scene.atmosphere.mie.g, 0.999);
  const auto sun_of = [](const core::Scene& scene) {
    return core::DirectionFromAngles(scene.sun.elevation_deg, scene.sun.azimuth_deg);
  };
  const core::Scene& toward = cases["g-0.999-toward-sun"].scene;
  EXPECT_LT(AngleDeg(ViewCentre(toward.camera), sun_of(toward)), 1e-9);
  const core::Scene& away = cases["g-0.999-away"].scene;
  EXPECT_GT(AngleDeg(ViewCentre(away.camera), sun_of(away)), 90.0);

  EXPECT_EQ(cases["sun-horizon"].scene.sun.elevation_deg, 0.0);
  EXPECT_EQ(cases["sun-6deg"].scene.sun.elevation_deg, -6.0);    // civil twilight ends
  EXPECT_EQ(cases["sun-18deg"].scene.sun.elevation_deg, -18.0);  // astronomical twilight ends

  EXPECT_EQ(cases["camera-on-ground"].scene.camera.position_km.y, 0.0);
  EXPECT_EQ(cases["camera-top-of-atmosphere"].scene.camera.position_km.y,
            defaults.atmosphere.planet.atmosphere_height_km);
  EXPECT_GE(cases["camera-far-in-space"].scene.camera.position_km.y,
            1000.0 * defaults.atmosphere.planet.atmosphere_height_km);
  EXPECT_EQ(cases["camera-far-in-space"].scene.camera.pitch_deg, -90.0);  // looking at the planet

  // Grazing: the view's centre is tangent to the planet, (R + h) cos(pitch) = R.
  const core::Scene& grazing = cases["grazing-ray"].scene;
  const double r = grazing.atmosphere.planet.radius_km;
  const double h = grazing.camera.position_km.y;
  EXPECT_GT(h, 0.0);
  EXPECT_LT(grazing.camera.pitch_deg, 0.0);
  EXPECT_NEAR((r + h) * std::cos(core::Radians(grazing.camera.pitch_deg)), r, 1e-9 * r);

  // The tiny planet keeps the camera inside its atmosphere, and its layers fit under the top.
  const core::Scene& tiny = cases["planet-1km"].scene;
  EXPECT_EQ(tiny.atmosphere.planet.radius_km, 1.0);
  EXPECT_LT(tiny.camera.position_km.y, tiny.atmosphere.planet.atmosphere_height_km);
  EXPECT_LT(tiny.atmosphere.ozone.peak_altitude_km + tiny.atmosphere.ozone.half_width_km,
            tiny.atmosphere.planet.atmosphere_height_km);
  EXPECT_EQ(cases["planet-1e6km"].scene.atmosphere.planet.radius_km, 1e6);

  const core::Atmosphere& vacuum = cases["vacuum"].scene.atmosphere;
  EXPECT_EQ(vacuum.rayleigh.scattering_per_km, core::Rgb(0.0));
  EXPECT_EQ(vacuum.mie.scattering_per_km, core::Rgb(0.0));
  EXPECT_EQ(vacuum.mie.absorption_per_km, core::Rgb(0.0));
  EXPECT_EQ(vacuum.ozone.absorption_per_km, core::Rgb(0.0));
  EXPECT_EQ(vacuum.planet.ground_albedo, core::Rgb(0.0));

  // Extreme irradiance, with the exposure against it: 1e5 is 2^16.6, 1e-4 is 2^-13.3.
  const core::Scene& bright = cases["bright-sun"].scene;
  const core::Scene& dim = cases["dim-sun"].scene;
  EXPECT_GT(bright.sun.irradiance.x, 1e4);
  EXPECT_LT(bright.camera.exposure_ev, 0.0);
  EXPECT_LT(dim.sun.irradiance.x, 1e-3);
  EXPECT_GT(dim.camera.exposure_ev, 0.0);
}

}  // namespace
}  // namespace sky::app
