// The Monte Carlo multiple-scattering reference: its single-scattering order against the
// deterministic integrator within its own stated noise, its phase samplers against the phase
// functions, reproducibility, and what multiple scattering and the ground add.
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "renderer/core/atmosphere.h"
#include "renderer/core/geometry.h"
#include "renderer/core/path_tracer.h"
#include "renderer/core/reference_integrator.h"
#include "tests/core/test_atmospheres.h"

namespace sky::core {
namespace {

struct View {
  double elevation_deg;
  double azimuth_deg;
};

struct SingleScatteringCase {
  std::string name;
  Atmosphere atmosphere;
  glm::dvec3 camera_km;
  double sun_elevation_deg;
  std::vector<View> views;
  long paths;
};

// Noise level asserted: |mc - ref| <= 4 sigma (+1e-15 for exact zeros), with sigma the estimate's
// own standard error, and sigma <= 2% of the reference so that the comparison means something.
void ExpectAgreesWithReference(const SingleScatteringCase& test) {
  const ReferenceIntegrator ref(test.atmosphere);
  const PathTracer tracer(test.atmosphere,
                          {.seed = 7, .paths = test.paths, .max_order = 1, .include_ground = false});
  const glm::dvec3 sun = DirectionFromAngles(test.sun_elevation_deg, 0.0);
  double worst_sigmas = 0.0;
  double worst_relative_sigma = 0.0;
  for (const View& v : test.views) {
    const glm::dvec3 view = DirectionFromAngles(v.elevation_deg, v.azimuth_deg);
    const Rgb expected = ref.SingleScattering(test.camera_km, view, sun, Rgb(1.0));
    const RadianceEstimate got = tracer.Radiance(test.camera_km, view, sun, Rgb(1.0));
    for (int c = 0; c < 3; ++c) {
      const double sigma = got.standard_error[c];
      EXPECT_LE(std::abs(got.radiance[c] - expected[c]), 4.0 * sigma + 1e-15)
          << test.name << " view " << v.elevation_deg << "/" << v.azimuth_deg << " channel " << c << ": mc "
          << got.radiance[c] << " ref " << expected[c] << " sigma " << sigma;
      EXPECT_LT(sigma, 0.02 * expected[c]) << test.name << " view " << v.elevation_deg << " channel " << c;
      worst_sigmas = std::max(worst_sigmas, std::abs(got.radiance[c] - expected[c]) / sigma);
      worst_relative_sigma = std::max(worst_relative_sigma, sigma / expected[c]);
    }
  }
  std::printf(
      "[ single ] %-16s %zu views x %ld paths: worst |mc - ref| = %.2f sigma, worst sigma/ref = %.4f\n",
      test.name.c_str(), test.views.size(), test.paths, worst_sigmas, worst_relative_sigma);
}

TEST(PathTracer, SingleScatteringMatchesReferenceForEarthDaytime) {
  ExpectAgreesWithReference(
      {"earth_daytime", Atmosphere{}, {0, 1.5, 0}, 30.0, {{3, 0}, {10, 90}, {1, 180}, {30, 45}}, 40000});
}

TEST(PathTracer, SingleScatteringMatchesReferenceAtSunset) {
  ExpectAgreesWithReference(
      {"earth_sunset", Atmosphere{}, {0, 0.2, 0}, 2.0, {{2, 0}, {5, 180}, {1, 90}}, 150000});
}

TEST(PathTracer, SingleScatteringMatchesReferenceFrom80Km) {
  // Straight down onto the black ground, and through the limb with a tangent altitude of ~20 km.
  const double limb = -Degrees(std::acos(6380.0 / 6440.0));
  ExpectAgreesWithReference(
      {"earth_80km", Atmosphere{}, {0, 80, 0}, 30.0, {{-90, 0}, {limb, 0}, {limb, 150}}, 80000});
}

TEST(PathTracer, SingleScatteringMatchesReferenceForMieOnlyHenyeyGreenstein) {
  Atmosphere mie = testing::Vacuum();
  mie.mie.scattering_per_km = Rgb(0.02, 0.03, 0.05);
  mie.mie.absorption_per_km = Rgb(0.002);
  mie.mie.phase = MiePhase::kHenyeyGreenstein;
  mie.mie.g = 0.7;
  ExpectAgreesWithReference({"mie_only_hg", mie, {0, 0.5, 0}, 20.0, {{5, 0}, {2, 120}, {15, -60}}, 40000});
}

TEST(PathTracer, SingleScatteringMatchesReferenceForAStiffLayer) {
  // Scale height 0.01 km, optical depth ~100 along the horizon: per-piece majorants must hold.
  Atmosphere stiff = testing::Vacuum();
  stiff.rayleigh.scattering_per_km = Rgb(1.0, 2.0, 4.0);
  stiff.rayleigh.scale_height_km = 0.01;
  ExpectAgreesWithReference({"stiff_0.01km", stiff, {0, 0.005, 0}, 10.0, {{2, 0}, {5, 90}, {1, 180}}, 40000});
}

// A uniform number in [0, 1) from an index (the splitmix64 finalizer of it).
double HashUniform(std::uint64_t i) {
  std::uint64_t z = i * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
}

// Random cosine-weighted directions of the hemisphere around +Y (up) or -Y (down): the flux
// through a horizontal plane is pi times the mean radiance over them, and the spread of the
// per-direction estimates is the standard error of that mean (directions and paths independent).
std::vector<glm::dvec3> CosineWeightedDirections(double up_sign, int count) {
  std::vector<glm::dvec3> directions;
  for (int i = 0; i < count; ++i) {
    const double sin_theta = std::sqrt(HashUniform(2 * i));
    const double phi = 2.0 * kPi * HashUniform(2 * i + 1);
    directions.push_back({sin_theta * std::cos(phi), up_sign * std::sqrt(1.0 - sin_theta * sin_theta),
                          sin_theta * std::sin(phi)});
  }
  return directions;
}

struct Flux {
  double value;
  double sigma;
};
Flux HemisphereFlux(const PathTracer& tracer, const glm::dvec3& camera, double up_sign,
                    const glm::dvec3& sun) {
  const std::vector<RadianceEstimate> estimates =
      tracer.RadianceBatch(camera, CosineWeightedDirections(up_sign, 40000), sun, Rgb(0.0, 1.0, 0.0));
  double sum = 0.0;
  double sum_squares = 0.0;
  for (const RadianceEstimate& e : estimates) {
    sum += e.radiance.g;
    sum_squares += e.radiance.g * e.radiance.g;
  }
  const double n = static_cast<double>(estimates.size());
  const double mean = sum / n;
  return {kPi * mean, kPi * std::sqrt(std::max(0.0, sum_squares / n - mean * mean) / (n - 1.0))};
}

// A conservative (non-absorbing) uniform Rayleigh slab of vertical optical depth 1 on a planet so
// large that it is plane-parallel: energy is conserved over all orders.
Atmosphere ConservativeSlab() {
  Atmosphere slab = testing::UniformRayleigh(Rgb(0.0, 0.01, 0.0));
  slab.planet.radius_km = 1e7;
  return slab;
}

TEST(PathTracer, ConservativeSlabOverBlackGroundConservesEnergy) {
  // Reflected flux at the top + diffuse flux reaching the ground = mu0 (1 - exp(-tau / mu0)): the
  // sunlight that did not pass straight through. Checks the weights of every order, not one.
  const Atmosphere slab = ConservativeSlab();
  const PathTracer tracer(slab, {.seed = 3, .paths = 2, .max_order = 1000, .include_ground = false});
  const glm::dvec3 sun = DirectionFromAngles(30.0, 0.0);
  const double mu0 = sun.y;
  const Flux up = HemisphereFlux(tracer, {0, 101, 0}, -1.0, sun);
  const Flux down = HemisphereFlux(tracer, {0, 0, 0}, +1.0, sun);
  const double expected = mu0 * (1.0 - std::exp(-1.0 / mu0));
  const double sigma = std::hypot(up.sigma, down.sigma);
  EXPECT_NEAR(up.value + down.value, expected, 4.0 * sigma);
  EXPECT_LT(sigma, 0.005 * expected);
  std::printf("[ energy ] black ground: up %.5f + down %.5f = %.5f, expected %.5f (sigma %.5f)\n", up.value,
              down.value, up.value + down.value, expected, sigma);
}

TEST(PathTracer, ConservativeSlabOverWhiteGroundReflectsEverything) {
  // With a white Lambertian ground nothing is absorbed: the flux leaving the top is mu0.
  Atmosphere slab = ConservativeSlab();
  slab.planet.ground_albedo = Rgb(1.0);
  const PathTracer tracer(slab, {.seed = 4, .paths = 2, .max_order = 1000, .include_ground = true});
  const glm::dvec3 sun = DirectionFromAngles(30.0, 0.0);
  const Flux up = HemisphereFlux(tracer, {0, 101, 0}, -1.0, sun);
  // The radiance seen from above holds the ground's own term too, so the whole mu0 E must leave.
  EXPECT_NEAR(up.value, sun.y, 4.0 * up.sigma);
  EXPECT_LT(up.sigma, 0.005 * sun.y);
  std::printf("[ energy ] white ground: up %.5f, expected %.5f (sigma %.5f)\n", up.value, sun.y, up.sigma);
}

TEST(PathTracer, VacuumGivesExactlyZeroAndTheBareGround) {
  const Atmosphere vacuum = testing::Vacuum();
  const glm::dvec3 sun = DirectionFromAngles(40.0, 10.0);
  for (bool ground : {false, true}) {
    const PathTracer tracer(vacuum, {.paths = 256, .include_ground = ground});
    for (double elevation : {90.0, 10.0, 0.0, -0.5, -30.0}) {
      for (const glm::dvec3 camera : {glm::dvec3(0, 1, 0), glm::dvec3(0, 5000, 0)}) {
        const RadianceEstimate e = tracer.Radiance(camera, DirectionFromAngles(elevation, 30), sun, Rgb(1.0));
        const bool sees_ground = ground && DistanceToGround(camera, DirectionFromAngles(elevation, 30),
                                                            PlanetCenter(6360.0), 6360.0);
        for (int c = 0; c < 3; ++c) {
          ASSERT_FALSE(std::isnan(e.radiance[c]));
          EXPECT_EQ(e.standard_error[c], 0.0);
          if (!sees_ground) {
            EXPECT_EQ(e.radiance[c], 0.0) << elevation;
          }
        }
      }
    }
  }
  // Seen straight down, the bare ground is albedo / pi * cos(sun zenith), every path alike.
  const PathTracer tracer(vacuum, {.paths = 256});
  const RadianceEstimate e = tracer.Radiance({0, 1, 0}, {0, -1, 0}, sun, Rgb(1.0, 2.0, 3.0));
  for (int c = 0; c < 3; ++c) {
    const double expected = 0.3 / kPi * sun.y * (c + 1.0);
    EXPECT_NEAR(e.radiance[c], expected, 1e-12 * expected);
  }
}

TEST(PathTracer, IsReproducibleAndIndependentOfThreads) {
  const Atmosphere earth;
  const glm::dvec3 camera{0, 1.5, 0};
  const glm::dvec3 sun = DirectionFromAngles(10.0, 0.0);
  const std::vector<glm::dvec3> views = {DirectionFromAngles(5, 0), DirectionFromAngles(40, 120),
                                         DirectionFromAngles(-10, 60)};
  const PathTracerOptions options{.seed = 42, .paths = 500};
  const auto batch = PathTracer(earth, options).RadianceBatch(camera, views, sun, Rgb(1.0));
  const auto again = PathTracer(earth, options).RadianceBatch(camera, views, sun, Rgb(1.0));
  PathTracerOptions threaded = options;
  threaded.threads = 3;
  const auto with_threads = PathTracer(earth, threaded).RadianceBatch(camera, views, sun, Rgb(1.0));
  PathTracerOptions reseeded = options;
  reseeded.seed = 43;
  const auto other_seed = PathTracer(earth, reseeded).RadianceBatch(camera, views, sun, Rgb(1.0));
  const PathTracer tracer(earth, options);
  for (size_t i = 0; i < views.size(); ++i) {
    EXPECT_EQ(batch[i].radiance, again[i].radiance);
    EXPECT_EQ(batch[i].standard_error, again[i].standard_error);
    EXPECT_EQ(batch[i].radiance, with_threads[i].radiance);
    EXPECT_EQ(batch[i].standard_error, with_threads[i].standard_error);
    EXPECT_EQ(batch[i].radiance, tracer.Radiance(camera, views[i], sun, Rgb(1.0), i).radiance);
    EXPECT_EQ(batch[i].paths, 500);
    for (int c = 0; c < 3; ++c) EXPECT_NE(batch[i].radiance[c], other_seed[i].radiance[c]);
  }
  // Directions get their own streams: the same view at two indices gives different estimates.
  EXPECT_NE(tracer.Radiance(camera, views[0], sun, Rgb(1.0), 0).radiance.b,
            tracer.Radiance(camera, views[0], sun, Rgb(1.0), 1).radiance.b);
}

// The difference a - b exceeds four standard errors of the difference in every channel.
void ExpectBrighterBeyondNoise(const RadianceEstimate& a, const RadianceEstimate& b,
                               const std::string& where) {
  for (int c = 0; c < 3; ++c) {
    EXPECT_GT(a.radiance[c] - b.radiance[c], 4.0 * std::hypot(a.standard_error[c], b.standard_error[c]))
        << where << " channel " << c << ": " << a.radiance[c] << " vs " << b.radiance[c];
  }
}

TEST(PathTracer, MultipleScatteringAndTheGroundAddLight) {
  const Atmosphere earth;
  const glm::dvec3 camera{0, 1.5, 0};
  const glm::dvec3 sun = DirectionFromAngles(30.0, 0.0);
  // Independent seeds, so that the differences are tested against the noise of both estimates.
  const PathTracer single(earth, {.seed = 1, .paths = 50000, .max_order = 1, .include_ground = false});
  const PathTracer black(earth, {.seed = 2, .paths = 50000, .include_ground = false});
  const PathTracer lit(earth, {.seed = 3, .paths = 50000, .include_ground = true});
  for (const auto& [elevation, azimuth] : {std::pair{60.0, 90.0}, {10.0, 180.0}, {2.0, 0.0}}) {
    const glm::dvec3 view = DirectionFromAngles(elevation, azimuth);
    const std::string where = "view " + std::to_string(elevation) + "/" + std::to_string(azimuth);
    const RadianceEstimate s = single.Radiance(camera, view, sun, Rgb(1.0));
    const RadianceEstimate m = black.Radiance(camera, view, sun, Rgb(1.0));
    ExpectBrighterBeyondNoise(m, s, where);
    const RadianceEstimate g = lit.Radiance(camera, view, sun, Rgb(1.0));
    std::printf(
        "[ orders ] earth sun 30, view %4.0f/%4.0f: all/single = %.3f %.3f %.3f (black ground), "
        "%.3f %.3f %.3f (albedo 0.3)\n",
        elevation, azimuth, m.radiance.r / s.radiance.r, m.radiance.g / s.radiance.g,
        m.radiance.b / s.radiance.b, g.radiance.r / s.radiance.r, g.radiance.g / s.radiance.g,
        g.radiance.b / s.radiance.b);
  }
  // Looking down from 10 km onto the ground: albedo 0.3 against 0 (the ground's own radiance
  // included).
  Atmosphere dark = earth;
  dark.planet.ground_albedo = Rgb(0.0);
  const glm::dvec3 down = DirectionFromAngles(-30.0, 180.0);
  ExpectBrighterBeyondNoise(
      lit.Radiance({0, 10, 0}, down, sun, Rgb(1.0)),
      PathTracer(dark, {.seed = 4, .paths = 20000}).Radiance({0, 10, 0}, down, sun, Rgb(1.0)),
      "looking down");
}

TEST(PathTracer, ExtremeCasesStayFinite) {
  struct Extreme {
    std::string name;
    Atmosphere atmosphere;
    glm::dvec3 camera_km;
  };
  std::vector<Extreme> cases;
  const auto add = [&](std::string name, auto edit, glm::dvec3 camera = {0, 1, 0}) {
    Atmosphere a;
    edit(a);
    cases.push_back({std::move(name), a, camera});
  };
  add("g_+0.999_cornette_shanks", [](Atmosphere& a) { a.mie.g = 0.999; });
  add("g_-0.999_henyey_greenstein", [](Atmosphere& a) {
    a.mie.g = -0.999;
    a.mie.phase = MiePhase::kHenyeyGreenstein;
  });
  add("scale_height_0.001km",
      [](Atmosphere& a) { a.rayleigh.scale_height_km = a.mie.scale_height_km = 0.001; }, {0, 0.0005, 0});
  add("coefficients_10_per_km", [](Atmosphere& a) {
    a.rayleigh.scattering_per_km = a.mie.scattering_per_km = a.mie.absorption_per_km = Rgb(10.0);
  });
  add("camera_at_10000km", [](Atmosphere&) {}, {0, 10000, 0});
  add("camera_below_ground", [](Atmosphere&) {}, {0, -2, 0});
  const glm::dvec3 sun = DirectionFromAngles(20.0, 0.0);
  for (const Extreme& e : cases) {
    const PathTracer tracer(e.atmosphere, {.paths = 300});
    for (double elevation : {89.0, 5.0, 0.0, -5.0, -89.0}) {
      const RadianceEstimate r =
          tracer.Radiance(e.camera_km, DirectionFromAngles(elevation, 10), sun, Rgb(1.0));
      for (int c = 0; c < 3; ++c) {
        EXPECT_TRUE(std::isfinite(r.radiance[c]) && r.radiance[c] >= 0.0) << e.name << " " << elevation;
        EXPECT_TRUE(std::isfinite(r.standard_error[c])) << e.name << " " << elevation;
      }
    }
  }
  // The camera far in space sees the lit planet, and a camera below the ground is clamped onto it.
  const PathTracer earth(Atmosphere{}, {.seed = 5, .paths = 2000});
  EXPECT_GT(earth.Radiance({0, 10000, 0}, {0, -1, 0}, sun, Rgb(1.0)).radiance.b, 0.0);
  const Rgb below = earth.Radiance({0, -2, 0}, DirectionFromAngles(10, 0), sun, Rgb(1.0)).radiance;
  const Rgb on = earth.Radiance({0, 0, 0}, DirectionFromAngles(10, 0), sun, Rgb(1.0)).radiance;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(below[c], on[c], 1e-9 * on[c]);  // same streams, same paths
}

// Histogram of sampled cosines in 20 bins against 2 pi times the phase integrated over each bin.
template <class Sample, class Phase>
void ExpectSamplesFollow(const Sample& sample, const Phase& phase, const std::string& name) {
  constexpr int kBins = 20;
  constexpr int kSamples = 200000;
  std::vector<int> counts(kBins, 0);
  for (int i = 0; i < kSamples; ++i) {
    const double mu = sample(i);
    ASSERT_TRUE(mu >= -1.0 && mu <= 1.0) << name;
    ++counts[std::min(kBins - 1, static_cast<int>((mu + 1.0) * 0.5 * kBins))];
  }
  for (int k = 0; k < kBins; ++k) {
    const double a = -1.0 + 2.0 * k / kBins;
    const double p = boost::math::quadrature::gauss_kronrod<double, 31>::integrate(
        [&](double mu) { return 2.0 * kPi * phase(mu); }, a, a + 2.0 / kBins, 10, 1e-12);
    const double observed = static_cast<double>(counts[k]) / kSamples;
    EXPECT_NEAR(observed, p, 4.0 * std::sqrt(p * (1.0 - p) / kSamples) + 1e-9) << name << " bin " << k;
  }
}

TEST(PathTracer, PhaseSamplersFollowThePhaseFunctions) {
  const auto uniform = [](std::uint64_t i) { return HashUniform(i); };
  ExpectSamplesFollow([&](int i) { return SampleRayleighCos(uniform(i)); }, RayleighPhase, "rayleigh");
  for (double g : {0.8, -0.5, 0.0, 0.99}) {
    ExpectSamplesFollow([&](int i) { return SampleHenyeyGreensteinCos(uniform(i), g); },
                        [&](double mu) { return HenyeyGreensteinPhase(mu, g); }, "hg " + std::to_string(g));
    ExpectSamplesFollow(
        [&](int i) {
          std::uint64_t k = static_cast<std::uint64_t>(i) << 20;
          return SampleCornetteShanksCos(g, [&] { return uniform(k++); });
        },
        [&](double mu) { return CornetteShanksPhase(mu, g); }, "cs " + std::to_string(g));
  }
}

}  // namespace
}  // namespace sky::core
