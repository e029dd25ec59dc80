// Atmosphere parameters (the SkyParams block, mirrored by sky::render::SkyParams in
// renderer/sky_params.h), densities, phase functions, stable ray–sphere roots, and the view-ray
// integrator and ground shading that the sky, terrain and LUT passes share. Variant defines: NO_MIE,
// NO_OZONE (terms left out), LIGHT_MARCH, TRANSMITTANCE_LUT and MULTIPLE_SCATTERING (lut_common.glsl).
layout(std140) uniform SkyParams {
  vec4 camera_from_center_km;  // xyz: camera minus planet centre (km), clamped above ground; w: its length (km)
  vec4 camera_forward;         // xyz: unit view direction at the image centre; w: unused
  vec4 camera_right;           // xyz: camera right times tan(fov_y / 2) * aspect (unitless); w: unused
  vec4 camera_up;              // xyz: camera up times tan(fov_y / 2) (unitless); w: unused
  vec4 sun_direction;          // xyz: unit vector toward the sun; w: cos of the sun's angular radius
  vec4 sun_irradiance;         // rgb: irradiance per channel (1 = default sun); w: disk factor 1/(pi a^2) (1/sr)
  vec4 rayleigh_scattering;    // rgb: scattering coefficient (1/km); w: scale height (km)
  vec4 mie_scattering;         // rgb: scattering coefficient (1/km); w: scale height (km)
  vec4 mie_extinction;         // rgb: scattering + absorption (1/km); w: g, clamped to [-0.999, 0.999]
  vec4 ozone_absorption;       // rgb: absorption at the tent's peak (1/km); w: peak altitude (km)
  vec4 planet;                 // x: ground radius (km); y: atmosphere height (km); z: ozone half width (km);
                               // w: camera altitude (km, >= 0)
  ivec4 samples;               // x: view samples; y: light samples; z: projection (0 perspective,
                               // 1 equirect); w: sun disk shown (0 or 1)
  vec4 viewport;               // xy: target size (pixels); zw: unused
  vec4 camera_position_km;     // xyz: the clamped camera relative to the scene origin (km); w: unused
  vec4 ground_albedo;          // rgb: the planet's ground and terrain albedo (unitless); w: unused
  vec4 lut_params;             // x: aerial-perspective volume depth (km); yzw: unused
};

const float kPi = 3.14159265358979;

// Roots t0 <= t1 of |o + t d| = R for a unit d, from b = dot(o, d) and c = (|o| - R)(|o| + R), in
// the stable form q = -b - sign(b) sqrt(b^2 - c), roots q and c / q (references.md pitfalls).
bool SolveSphere(float b, float c, out float t0, out float t1) {
  t0 = 0.0;
  t1 = 0.0;
  float disc = b * b - c;
  if (disc < 0.0) return false;
  float q = -b - (b >= 0.0 ? 1.0 : -1.0) * sqrt(disc);
  if (q == 0.0) return true;  // b = c = 0: a ray from the sphere, tangent to it
  float other = c / q;
  t0 = min(q, other);
  t1 = max(q, other);
  return true;
}

// Altitude (km) at distance t along a ray from altitude h0 and radius r0 with b = r0 cos(zenith):
// h0 + t(t + 2b) / (r(t) + r0), which keeps float rounding relative to the altitude change
// (docs/conventions.md, the reference integrator does the same in double).
float AltitudeAlong(float h0, float r0, float b, float t) {
  float w = t * (t + 2.0 * b);
  float r = sqrt(max(r0 * r0 + w, 0.0));
  return h0 + w / max(r + r0, 1e-30);
}

// Relative densities (Rayleigh, Mie, ozone) at altitude h, clamped to [0, atmosphere height].
vec3 Densities(float h) {
  h = clamp(h, 0.0, planet.y);
  float rayleigh = exp(-h / max(rayleigh_scattering.w, 1e-30));
#ifdef NO_MIE
  float mie = 0.0;  // Mie scattering and absorption are zero: its density is never needed
#else
  float mie = exp(-h / max(mie_scattering.w, 1e-30));
#endif
#ifdef NO_OZONE
  float ozone = 0.0;  // ozone absorption is zero
#else
  float ozone = max(0.0, 1.0 - abs(h - ozone_absorption.w) / max(planet.z, 1e-30));
#endif
  return vec3(rayleigh, mie, ozone);
}

// Extinction (1/km) per channel: beta_R rho_R + (beta_Ms + beta_Ma) rho_M + beta_O rho_O.
vec3 Extinction(vec3 densities) {
  return rayleigh_scattering.rgb * densities.x + mie_extinction.rgb * densities.y +
         ozone_absorption.rgb * densities.z;
}

// 1 - exp(-x) for x >= 0 without cancellation: -expm1(-x), which GLSL lacks. Below 0.1 a Horner series
// (its first omitted term, x^6 / 720, is below 2e-9 relative there); above it 1 - exp(-x) loses at most
// 6e-8 / 0.095, about 6e-7 relative. Bounded for any x: 1 at x = inf, 0 at x = 0, never NaN for x >= 0.
float OneMinusExp(float x) {
  if (x < 0.1) return x * (1.0 - x * (0.5 - x * (1.0 / 6.0 - x * (1.0 / 24.0 - x * (1.0 / 120.0)))));
  return 1.0 - exp(-x);
}

vec3 OneMinusExp(vec3 x) { return vec3(OneMinusExp(x.r), OneMinusExp(x.g), OneMinusExp(x.b)); }

// (1 - exp(-x)) / x for x >= 0, 1 at x = 0 and 0 at x = inf (no 0 / 0).
float OneMinusExpOverX(float x) {
  if (x < 0.1) return 1.0 - x * (0.5 - x * (1.0 / 6.0 - x * (1.0 / 24.0 - x * (1.0 / 120.0))));
  return (1.0 - exp(-x)) / x;
}

// The mean of exp(-h / H) over a step whose altitude runs from ha through hm (its middle) to hb.
// With u in [-1, 1] along the step, h(u) = hm + (dh / 2) u + kappa u^2 (a ray's altitude is convex:
// kappa = (ha + hb) / 2 - hm >= 0): for kappa = 0 the mean is exactly exp(-(hm - dh / 2) / H) (1 - e^-x) / x
// with x = dh / H; to first order in kappa the curvature lowers it by the factor exp(-m2 kappa / H), m2 =
// 1 + 2 / a^2 - 2 coth(a) / a (a = x / 2) the second moment of u under the linear profile, which goes
// from 1/3 (a flat step: Simpson's weight) to 1 (a steep one: the chord through the ends). Measured on
// grazing Earth paths (H = 8 km) against a fine quadrature: within 0.3 % for steps of up to 2.5 e-folds
// and 0.2 scale heights of curvature, where the midpoint rule is 14 % off and the chord 14 % off.
// The exponent's base is kept >= 0 (never overflows) and (1 - e^-x) / x is never 0 / 0: a density that
// underflows stays 0, never NaN.
float MeanExponential(float ha, float hm, float hb, float scale_height) {
  float inv_h = 1.0 / max(scale_height, 1e-30);
  float dh = abs(hb - ha);
  float kappa = max(0.5 * (ha + hb) - hm, 0.0);
  float x = dh * inv_h;
  float a = 0.5 * x;
  // One exp for e^-x, shared by (1 - e^-x) / x and coth(a) = (1 + e^-x) / (1 - e^-x); series where they
  // cancel (below 0.1 and 0.5).
  float e = exp(-x);
  float ratio =
      x < 0.1 ? 1.0 - x * (0.5 - x * (1.0 / 6.0 - x * (1.0 / 24.0 - x * (1.0 / 120.0)))) : (1.0 - e) / x;
  float m2 = a < 0.5 ? 1.0 / 3.0 + a * a * (2.0 / 45.0 - a * a * (4.0 / 945.0))
                     : 1.0 + 2.0 * ((1.0 - e) - a * (1.0 + e)) / (a * a * (1.0 - e));
  float low = max(hm - 0.5 * dh + m2 * kappa, 0.0);
  return exp(-low * inv_h) * ratio;
}

// The integral of the ozone tent max(0, 1 - |x - peak| / width) over x < h (km): piecewise quadratic.
float OzoneTentIntegral(float h, float peak, float width) {
  float below = clamp(h - (peak - width), 0.0, width);  // the rising side's part under h
  float above = clamp(h - peak, 0.0, width);            // the falling side's
  return below * below / (2.0 * width) + above - above * above / (2.0 * width);
}

// The tent's mean over altitudes from ha to hb, the altitude linear between them: (F(hb) - F(ha)) / (hb - ha)
// with F its integral (OzoneTentIntegral), exact across a corner; its value at the middle where the two
// are too close for the difference.
float OzoneTentMean(float ha, float hb, float peak, float width) {
  float dh = hb - ha;
  if (abs(dh) < 1e-3 * width) return max(0.0, 1.0 - abs(0.5 * (ha + hb) - peak) / width);
  return (OzoneTentIntegral(hb, peak, width) - OzoneTentIntegral(ha, peak, width)) / dh;
}

// Mean relative densities (Rayleigh, Mie, ozone) over a step with altitudes ha, hm and hb at its start,
// middle and end (clamped to [0, atmosphere height]): the exponentials by MeanExponential, exact for a
// straight climb of any steepness; the ozone tent over the step's two halves, the altitude linear on each
// (OzoneTentMean: exact across the tent's corners, the altitude's curvature kept to second order by the
// middle). Simpson's rule, which had been used, is exact for the curvature but not across a corner: the
// raymarch at 8 x 2 samples was 4.6 % off the reference, now 2.0 % (tests/renderer/sky_renderer_test.cpp,
// ErrorFallsWithSamples); Simpson's rule where no corner lies inside a step gave the same figures and cost
// the raymarch 3 % more. MeanDensitiesWithoutOzone: the same with the ozone 0 (a pass that integrates the
// tent apart: transmittance_lut.frag.glsl).
vec3 MeanDensitiesWithoutOzone(float ha, float hm, float hb) {
  float top = planet.y;
  ha = clamp(ha, 0.0, top);
  hm = clamp(hm, 0.0, top);
  hb = clamp(hb, 0.0, top);
  float rayleigh = MeanExponential(ha, hm, hb, rayleigh_scattering.w);
#ifdef NO_MIE
  float mie = 0.0;
#else
  float mie = MeanExponential(ha, hm, hb, mie_scattering.w);
#endif
  return vec3(rayleigh, mie, 0.0);
}

vec3 MeanDensities(float ha, float hm, float hb) {
  vec3 densities = MeanDensitiesWithoutOzone(ha, hm, hb);
#ifndef NO_OZONE
  float top = planet.y;
  ha = clamp(ha, 0.0, top);
  hm = clamp(hm, 0.0, top);
  hb = clamp(hb, 0.0, top);
  float width = max(planet.z, 1e-30);
  float peak = ozone_absorption.w;
  densities.z = 0.5 * (OzoneTentMean(ha, hm, peak, width) + OzoneTentMean(hm, hb, peak, width));
#endif
  return densities;
}

// Phase functions (1/sr) of cos_theta between the view direction and the direction to the sun
// (references.md): Rayleigh 3/(16 pi) (1 + c^2); Cornette–Shanks and Henyey–Greenstein.
float RayleighPhase(float c) { return 3.0 / (16.0 * kPi) * (1.0 + c * c); }

float MiePhase(float c, float g) {
  float k = max(1.0 + g * g - 2.0 * g * c, 1e-20);
  float k32 = k * sqrt(k);
#ifdef MIE_PHASE_HG
  return (1.0 - g * g) / (4.0 * kPi * k32);
#else
  return 3.0 / (8.0 * kPi) * (1.0 - g * g) * (1.0 + c * c) / ((2.0 + g * g) * k32);
#endif
}

#ifdef TRANSMITTANCE_LUT
// Defined in lut_common.glsl, which follows this chunk in every program of the LUT method.
vec3 TransmittanceToTopLut(float h, float mu);
#endif
#ifdef MULTIPLE_SCATTERING
vec3 MultipleScatteringLut(float h, float mu_s);
#endif
#if defined(TERRAIN_SHADOW) || defined(TERRAIN_SHAFTS)
float TerrainSunVisibility(vec3 q, vec3 n);  // terrain_shadow.glsl
float TerrainShadowTopKm();
#endif

// Optical depth (per channel) from a point at altitude h and radius r, b = dot(point - centre, direction),
// along the ray to length_km (the top of the atmosphere), in m steps. The ray is split at its perigee
// (t = -b, where it stops descending), so the altitude is monotone on each piece and the steps' mean
// densities (MeanDensities, from the altitudes at a step's ends and middle) hold; each piece gets half the
// steps (all of them when it is the only one), with boundaries dense near its lowest point, L (k / n)^2,
// where the air is densest.
vec3 LightOpticalDepth(float h, float r, float b, float length_km, int m) {
  float perigee = clamp(-b, 0.0, length_km);
  int descending = perigee > 0.0 && m > 1 ? m / 2 : 0;
  vec3 depth = vec3(0.0);
  // The descending piece [0, perigee], dense at its end.
  float previous = 0.0;
  float h_previous = h;
  for (int i = 1; i <= descending; ++i) {
    float v = float(descending - i) / float(descending);
    float next = perigee * (1.0 - v * v);
    float h_next = AltitudeAlong(h, r, b, next);
    float h_mid = AltitudeAlong(h, r, b, 0.5 * (previous + next));
    depth += Extinction(MeanDensities(h_previous, h_mid, h_next)) * (next - previous);
    previous = next;
    h_previous = h_next;
  }
  // The rising piece [start, length_km], dense at its start.
  float start = previous;
  float rising = length_km - start;
  int n = m - descending;
  for (int i = 1; i <= n; ++i) {
    float v = float(i) / float(n);
    float next = start + rising * v * v;
    float h_next = AltitudeAlong(h, r, b, next);
    float h_mid = AltitudeAlong(h, r, b, 0.5 * (previous + next));
    depth += Extinction(MeanDensities(h_previous, h_mid, h_next)) * (next - previous);
    previous = next;
    h_previous = h_next;
  }
  return depth;
}

// Transmittance from a point at altitude h and radius r toward the sun, b = dot(point - centre, sun);
// 0 in the planet's shadow.
vec3 SunTransmittance(float h, float r, float b) {
  float ground_t0;
  float ground_t1;
  if (b < 0.0 && SolveSphere(b, h * (r + planet.x), ground_t0, ground_t1)) return vec3(0.0);
#if defined(TRANSMITTANCE_LUT)
  // The LUT method: the transmittance LUT's value for the ray to the top (Bruneton 2017, section 4).
  return TransmittanceToTopLut(h, clamp(b / max(r, 1e-30), -1.0, 1.0));
#elif defined(LIGHT_MARCH)
  float top_t0;
  float top_t1;
  SolveSphere(b, (h - planet.y) * (r + planet.x + planet.y), top_t0, top_t1);
  return exp(-LightOpticalDepth(h, r, b, max(top_t1, 0.0), samples.y));
#else
  // LIGHT_MARCH off (light_samples = 0): the sun path is treated as unattenuated. A cheap
  // approximation that is wrong at sunset; only the planet's shadow is kept.
  return vec3(1.0);
#endif
}

// (1 - exp(-sigma dt)) / sigma: the analytic integral of a segment with constant extinction
// (Hillaire 2015, "Physically based and unified volumetric rendering"), as dt (1 - e^-x) / x with x =
// sigma dt (OneMinusExpOverX): no cancellation for a tiny x, 1 / sigma without overflow for x in the
// thousands, dt at zero density (no 0 / 0).
vec3 SegmentIntegral(vec3 sigma, float dt) {
  vec3 x = max(sigma * dt, vec3(0.0));
  return dt * vec3(OneMinusExpOverX(x.r), OneMinusExpOverX(x.g), OneMinusExpOverX(x.b));
}

// The top (km) of the scattering layer: kScatteringLayerScaleHeights scale heights of the thickest
// scattering constituent, above which Rayleigh and Mie densities are below e^-30 of the ground's, so the
// light scattered there is nothing. For Earth it is far above the atmosphere (240 km); for stiff media
// (a scale height of metres) it keeps the view march's samples where the light comes from
// (docs/limitations.md).
const float kScatteringLayerScaleHeights = 30.0;

float ScatteringLayerTop() {
  float thickest = 0.0;
  if (any(greaterThan(rayleigh_scattering.rgb, vec3(0.0)))) thickest = rayleigh_scattering.w;
#ifndef NO_MIE
  if (any(greaterThan(mie_scattering.rgb, vec3(0.0)))) thickest = max(thickest, mie_scattering.w);
#endif
  return kScatteringLayerScaleHeights * thickest;
}

// Optical depth along the view ray from t0 to t1 (km), outside the scattering layer: the ozone's and the
// negligible tails of the others, by 8 midpoint samples (the ozone tent spans tens of km).
vec3 OpticalDepthAlong(float h0, float r0, float b, float t0, float t1) {
  vec3 depth = vec3(0.0);
  if (!(t1 > t0)) return depth;
  float dt = (t1 - t0) / 8.0;
  for (int i = 0; i < 8; ++i) {
    float t = t0 + (float(i) + 0.5) * dt;
    depth += Extinction(Densities(max(AltitudeAlong(h0, r0, b, t), 0.0))) * dt;
  }
  return depth;
}

// The view march's sample placement (MarchView): cells of the first optical-depth estimate, and the
// share of the segments placed by that estimate's transmittance drop (the rest by distance).
const int kEstimateCells = 8;
const float kOpticalDepthShare = 0.5;

// A break point that is not on the ray (km).
const float kNoBreak = 3.0e38;

// The interval [t0, t1] (km) of a ray from radius r0 (altitude h0, b = dot(o, d), b_sun = dot(o, s),
// d_dot_s = dot(d, s), o the camera minus the planet's centre) inside the planet's shadow: the cylinder of
// the ground's radius behind the planet along the sun direction s. |o_perp + t d_perp|^2 = R^2 with
// x_perp = x - (x.s) s: a t^2 + 2 b' t + c = 0, a = 1 - d_dot_s^2, b' = b - b_sun d_dot_s, and c =
// |o|^2 - b_sun^2 - R^2 = h0 (r0 + R) - b_sun^2, which keeps float from cancelling r0^2 - R^2. False when
// the ray misses the shadow.
bool ShadowInterval(float b, float b_sun, float d_dot_s, float h0, float r0, out float t0, out float t1) {
  t0 = 0.0;
  t1 = 0.0;
  float a = max(1.0 - d_dot_s * d_dot_s, 0.0);
  if (a < 1e-8) return false;
  float b_perp = b - b_sun * d_dot_s;
  float c = h0 * (r0 + planet.x) - b_sun * b_sun;
  float disc = b_perp * b_perp - a * c;
  if (disc <= 0.0) return false;
  float q = -b_perp - (b_perp >= 0.0 ? 1.0 : -1.0) * sqrt(disc);
  float root0 = q / a;
  float root1 = q != 0.0 ? c / q : root0;
  t0 = min(root0, root1);
  t1 = max(root0, root1);
  // Only the part behind the planet, dot(p, s) = b_sun + t d_dot_s < 0, is in shadow (inside the cylinder
  // on the sun's side the air is lit; between the two the ray passes through the planet).
  if (d_dot_s < 0.0) t0 = max(t0, -b_sun / d_dot_s);
  if (d_dot_s > 0.0) t1 = min(t1, -b_sun / d_dot_s);
  if (d_dot_s == 0.0 && b_sun >= 0.0) return false;
  return t1 > t0;
}

// A view ray's start: its position minus the planet's centre (km), that length r and the altitude h (km,
// >= 0), and the unit direction toward the sun there.
struct MarchOrigin {
  vec3 from_center;
  float r;
  float h;
  vec3 sun;
};

MarchOrigin CameraOrigin() {
  return MarchOrigin(camera_from_center_km.xyz, camera_from_center_km.w, planet.w, sun_direction.xyz);
}

// What the view march returns: in-scattered radiance per unit of sun irradiance, the transmittance
// from the camera to the segment's end, whether the ray ends on the planet's sphere, and where the
// segment ends (km along the ray; 0 when the ray misses the atmosphere).
struct ViewMarch {
  vec3 inscatter;
  vec3 transmittance;
  bool hits_ground;
  float t_end;
  vec3 shaft_loss;  // TERRAIN_SHAFTS: the single scattering the terrain's shadow took out of inscatter
};

// Single scattering along the unit view direction d from the camera, up to t_limit km (the terrain's
// distance, or a huge value for the open sky), stopped by the top of the atmosphere and the ground.
// Segment boundaries t_begin + L (k / N)^2 from a camera inside the atmosphere, where the densest air
// is near the camera; uniform from a camera in space. Each segment is integrated analytically at its
// midpoint (SegmentIntegral), with the planet's shadow and the light march toward the sun there.
// sample_count >= 1 segments (MarchView: the scene's view samples). Without stop_at_ground the march
// goes on below the planet's sphere (the densities and sun of its surface, altitude clamped at 0), so that
// values along neighbouring directions stay smooth for an interpolating volume (the aerial perspective's).
// `origin`: where the ray starts and the sun it sees (the camera's, CameraOrigin, or a LUT texel's).
// MarchBetween marches only the part of the ray beyond t_start km (the transmittance and in-scattering of
// [t_start, t_limit] alone, as if the ray began there: a piece of a longer march, the aerial-perspective
// volume's slice); MarchFrom is MarchBetween from 0.
ViewMarch MarchBetween(MarchOrigin origin, vec3 d, float t_start, float t_limit, int sample_count,
                       bool stop_at_ground) {
  vec3 s = origin.sun;
  vec3 oc = origin.from_center;
  float r0 = origin.r;
  float h0 = origin.h;
  float ground_radius = planet.x;
  float top_height = planet.y;
  float b = dot(oc, d);
  float b_sun0 = dot(oc, s);
  float d_dot_s = dot(d, s);
  float cos_theta = clamp(d_dot_s, -1.0, 1.0);
  float g = mie_extinction.w;
  vec3 rayleigh = rayleigh_scattering.rgb * RayleighPhase(cos_theta);
#ifdef NO_MIE
  vec3 mie = vec3(0.0);
#else
  vec3 mie = mie_scattering.rgb * MiePhase(cos_theta, g);
#endif

  ViewMarch march;
  march.inscatter = vec3(0.0);
  march.transmittance = vec3(1.0);
  march.hits_ground = false;
  march.t_end = 0.0;
  march.shaft_loss = vec3(0.0);
  vec3 depth = vec3(0.0);  // optical depth from the camera (or the atmosphere's entry) so far
  float top_t0;
  float top_t1;
  if (SolveSphere(b, (h0 - top_height) * (r0 + ground_radius + top_height), top_t0, top_t1) &&
      top_t1 > t_start) {
    float t_begin = max(top_t0, t_start);
    float t_end = top_t1;
    float ground_t0;
    float ground_t1;
    if (stop_at_ground && b < 0.0 && SolveSphere(b, h0 * (r0 + ground_radius), ground_t0, ground_t1)) {
      march.hits_ground = true;
      t_end = min(t_end, max(ground_t0, 0.0));
    }
    t_end = min(t_end, t_limit);
    march.t_end = max(t_end, 0.0);
    // The samples go where the light is scattered: within the scattering layer (ScatteringLayerTop)
    // when it is thinner than the atmosphere; the ray's parts outside it only attenuate (ozone).
    float march_begin = t_begin;
    float march_end = t_end;
    bool quadratic = t_begin <= 0.0;
    vec3 depth_after = vec3(0.0);
    float layer = ScatteringLayerTop();
    if (layer < top_height && t_end > t_begin) {
      float layer_t0;
      float layer_t1;
      if (SolveSphere(b, (h0 - layer) * (r0 + ground_radius + layer), layer_t0, layer_t1) && layer_t1 > t_begin) {
        march_begin = clamp(layer_t0, t_begin, t_end);
        march_end = clamp(layer_t1, march_begin, t_end);
      } else {
        march_begin = t_end;
        march_end = t_end;
      }
      depth = OpticalDepthAlong(h0, r0, b, t_begin, march_begin);
      depth_after = OpticalDepthAlong(h0, r0, b, march_end, t_end);
      quadratic = march_begin <= 0.0;
    }
    if (march_end > march_begin) {
      // Break points inside the march: the perigee (the altitude stops falling, so each step's altitude
      // is monotone) and where the ray enters or leaves the planet's shadow (ShadowInterval), sorted.
      float length_km = march_end - march_begin;
      float shadow_t0;
      float shadow_t1;
      bool shadowed = ShadowInterval(b, b_sun0, d_dot_s, h0, r0, shadow_t0, shadow_t1);
      float breaks[3] = float[3](-b, shadowed ? shadow_t0 : -1.0, shadowed ? shadow_t1 : -1.0);
      for (int k = 0; k < 3; ++k) {
        if (!(breaks[k] > march_begin && breaks[k] < march_end)) breaks[k] = kNoBreak;
      }
      for (int k = 0; k < 2; ++k) {
        for (int m = 0; m < 2 - k; ++m) {
          float low = min(breaks[m], breaks[m + 1]);
          breaks[m + 1] = max(breaks[m], breaks[m + 1]);
          breaks[m] = low;
        }
      }
      int break_count = 0;
      for (int k = 0; k < 3; ++k) {
        if (breaks[k] < kNoBreak && break_count < sample_count - 1) ++break_count;
      }
      // A cheap first estimate of the optical depth along [march_begin, march_end]: kEstimateCells cells
      // (quadratic from a camera inside, uniform from space) with the break points as extra nodes, each
      // cell's extinction from MeanDensities at its ends and middle, one number per node (the largest
      // channel). Only sunlit cells add to the transmittance drop below (none is lit: distance only).
      float node_t[kEstimateCells + 4];
      float node_w[kEstimateCells + 4];
      int break_node[4];
      node_t[0] = march_begin;
      node_w[0] = 0.0;  // the lit transmittance drop so far, then the warp
      int nodes = 1;
      int next_break = 0;
      float tau = 0.0;
      float h_previous = max(AltitudeAlong(h0, r0, b, march_begin), 0.0);
      for (int j = 1; j <= kEstimateCells; ++j) {
        float u = float(j) / float(kEstimateCells);
        float t_grid = j == kEstimateCells ? march_end : march_begin + length_km * (quadratic ? u * u : u);
        for (int k = 0; k < 4; ++k) {
          bool at_break = next_break < break_count && breaks[next_break] < t_grid;
          if (!at_break && k > 0) break;
          float t_node = at_break ? breaks[next_break] : t_grid;
          if (at_break) break_node[next_break++] = nodes;
          float t_mid = 0.5 * (t_node + node_t[nodes - 1]);
          float h_node = max(AltitudeAlong(h0, r0, b, t_node), 0.0);
          float h_mid = max(AltitudeAlong(h0, r0, b, t_mid), 0.0);
          vec3 sigma_cell = Extinction(MeanDensities(h_previous, h_mid, h_node));
          float sigma_least = min(min(sigma_cell.r, sigma_cell.g), sigma_cell.b);
          float tau_next = tau + sigma_least * (t_node - node_t[nodes - 1]);
          bool lit = !(shadowed && t_mid > shadow_t0 && t_mid < shadow_t1);
          // e^-tau - e^-tau_next without cancellation: e^-tau (1 - e^-(tau_next - tau)).
          node_w[nodes] = node_w[nodes - 1] + (lit ? exp(-tau) * OneMinusExp(tau_next - tau) : 0.0);
          node_t[nodes] = t_node;
          tau = tau_next;
          h_previous = h_node;
          ++nodes;
          if (!at_break) break;
        }
      }
      // The warp W(t) in [0, 1] whose equal steps are the segments: (1 - kOpticalDepthShare) of the
      // distance warp (sqrt((t - t0) / L) from inside, (t - t0) / L from space, as before this placement)
      // plus kOpticalDepthShare of the estimate's sunlit transmittance drop, the integral of e^-tau dtau
      // over the lit cells, normalized: on an optically thin ray, the optical depth's share. W is linear
      // in t within a cell.
      float drop_total = node_w[nodes - 1];
      for (int j = 0; j < nodes; ++j) {
        float x = clamp((node_t[j] - march_begin) / length_km, 0.0, 1.0);
        float distance_warp = quadratic ? sqrt(x) : x;
        float drop = drop_total > 1e-30 ? node_w[j] / drop_total : distance_warp;
        node_w[j] = mix(distance_warp, drop, kOpticalDepthShare);
      }
      node_w[nodes - 1] = 1.0;
      break_node[break_count] = nodes - 1;
      // The count per piece between break points: piece k ends at segment round(N W(break k)), at least
      // one segment per piece; the segments of a piece are equal steps of W.
      int piece = 0;
      int piece_first = 0;  // segments before this piece
      int first_rounded = int(floor(float(sample_count) * node_w[break_node[0]] + 0.5));
      int piece_last = break_count > 0 ? clamp(first_rounded, 1, sample_count - break_count) : sample_count;
      float piece_w0 = 0.0;
      int cell = 0;
      float previous = march_begin;
      h_previous = max(AltitudeAlong(h0, r0, b, march_begin), 0.0);
      for (int i = 1; i <= sample_count; ++i) {
        if (i > piece_last) {
          piece_w0 = node_w[break_node[piece]];
          piece_first = piece_last;
          ++piece;
          int rounded = int(floor(float(sample_count) * node_w[break_node[piece]] + 0.5));
          int latest = sample_count - break_count + piece;  // leaves one segment for each piece after this one
          piece_last = piece < break_count ? clamp(rounded, piece_first + 1, latest) : sample_count;
        }
        float next;
        if (i == piece_last) {
          next = node_t[break_node[piece]];
        } else {
          float piece_w1 = node_w[break_node[piece]];
          float target = mix(piece_w0, piece_w1, float(i - piece_first) / float(piece_last - piece_first));
          while (cell < nodes - 2 && node_w[cell + 1] < target) ++cell;
          float span = node_w[cell + 1] - node_w[cell];
          float f = span > 0.0 ? clamp((target - node_w[cell]) / span, 0.0, 1.0) : 0.0;
          next = mix(node_t[cell], node_t[cell + 1], f);
        }
        next = max(next, previous);
        float dt = next - previous;
        float h_next = max(AltitudeAlong(h0, r0, b, next), 0.0);
        float t = 0.5 * (previous + next);
        float w = t * (t + 2.0 * b);
        float r = sqrt(max(r0 * r0 + w, 0.0));
        float h = max(h0 + w / max(r + r0, 1e-30), 0.0);
        // The step's attenuation from its mean densities (MeanDensities), so a thick step through a
        // changing density keeps its optical depth; its source (density x sun) at its midpoint, where
        // the density and the sun's transmittance pair up. (With one constituent rho_mean (1 - e^-tau) /
        // sigma_mean would be exact if the sun's transmittance were constant over the step; it is not at
        // sunset and twilight, where rho x T_sun varies less than rho: measured worse there,
        // docs/conventions.md.)
        vec3 mean_densities = MeanDensities(h_previous, h, h_next);
        vec3 sigma = Extinction(mean_densities);
        vec3 densities = Densities(h);
        previous = next;
        h_previous = h_next;
        float b_sun = b_sun0 + t * d_dot_s;
        vec3 sun = SunTransmittance(h, max(r, ground_radius), b_sun);
        vec3 source = (rayleigh * densities.x + mie * densities.y) * sun;
#ifdef TERRAIN_SHAFTS
        // Light shafts: the sun's single scattering only where the terrain does not hide the sun (the
        // shadow map at the step's midpoint, relative to the camera); the higher orders stay unshadowed.
        // (Only below the hills' top: no hill shadows the air above it.)
        float sun_visible =
            h < TerrainShadowTopKm() ? TerrainSunVisibility(oc - camera_from_center_km.xyz + t * d, vec3(0.0)) : 1.0;
        march.shaft_loss += exp(-depth) * source * (1.0 - sun_visible) * SegmentIntegral(sigma, dt);
        source *= sun_visible;
#endif
#ifdef MULTIPLE_SCATTERING
        // Hillaire 2020, section 5.5: every higher order as sigma_s x Psi_ms(h, mu_s) of the MS LUT.
        float mu_s = clamp(b_sun / max(r, ground_radius), -1.0, 1.0);
        source += (rayleigh_scattering.rgb * densities.x + mie_scattering.rgb * densities.y) *
                  MultipleScatteringLut(h, mu_s);
#endif
        march.inscatter += exp(-depth) * source * SegmentIntegral(sigma, dt);
        depth += sigma * dt;
      }
    }
    depth += depth_after;
  }
  march.transmittance = exp(-depth);
  return march;
}

ViewMarch MarchFrom(MarchOrigin origin, vec3 d, float t_limit, int sample_count, bool stop_at_ground) {
  return MarchBetween(origin, d, 0.0, t_limit, sample_count, stop_at_ground);
}

// MarchFrom the camera.
ViewMarch MarchViewSamples(vec3 d, float t_limit, int sample_count, bool stop_at_ground) {
  return MarchFrom(CameraOrigin(), d, t_limit, sample_count, stop_at_ground);
}

// MarchView with the scene's view sample count.
ViewMarch MarchView(vec3 d, float t_limit) { return MarchViewSamples(d, t_limit, samples.x, true); }

// ---- The sky's irradiance LUT (docs/conventions.md, "Light on the ground"): irradiance on a horizontal
// surface from the sky (per unit of sun irradiance), by the sun's cos zenith (columns, linear over [-1, 1])
// and the altitude (rows, h = H y^2, H = min(top, kSkyIrradianceTopKm): crowded near the ground; no lit
// surface is higher), texel centres at the ends (Bruneton 2017,
// GetTextureCoordFromUnitRange). The nodes are renderer/core/sky_irradiance.h's table.
uniform sampler2D sky_irradiance_lut;

// Bruneton 2017 (functions.glsl, GetTextureCoordFromUnitRange): the first and last texel centres of an
// axis of n texels hold the values at 0 and 1, so a lookup never extrapolates.
float TextureCoordFromUnitRange(float x, float n) { return 0.5 / n + x * (1.0 - 1.0 / n); }

vec3 SkyIrradianceLut(float h, float mu_s) {
  vec2 size = vec2(textureSize(sky_irradiance_lut, 0));
  float x = clamp(0.5 * mu_s + 0.5, 0.0, 1.0);
  float y = sqrt(clamp(h / max(min(planet.y, kSkyIrradianceTopKm), 1e-30), 0.0, 1.0));
  return texture(sky_irradiance_lut, vec2(TextureCoordFromUnitRange(x, size.x), TextureCoordFromUnitRange(y, size.y))).rgb;
}

// Radiance leaving a Lambertian surface point (per unit of sun irradiance times sun_irradiance):
// albedo / pi x E x (T_sun max(0, N.L) + E_sky (1 + N.up) / 2), T_sun the transmittance to the sun from the
// point (0 in the planet's shadow) and E_sky the sky's irradiance on a horizontal surface there
// (SkyIrradianceLut), of which a tilted surface sees the fraction (1 + N.up) / 2 of a uniform sky (the
// part of its hemisphere above the horizon; the light from the ground below it is left out); the
// sky light is not occluded by the terrain. sun_visibility: the fraction of the sun the terrain leaves
// visible (its shadow map, terrain_shadow.glsl; 1 elsewhere). h, r: the
// point's altitude and radius (km); b_sun = dot(point - centre, sun); n: unit normal; up: unit radial
// direction.
vec3 SurfaceRadianceShadowed(vec3 albedo, float h, float r, float b_sun, vec3 n, vec3 up, float sun_visibility) {
  float radius = max(r, planet.x);
  vec3 sun = SunTransmittance(max(h, 0.0), radius, b_sun) * sun_visibility;
  float direct = max(dot(n, sun_direction.xyz), 0.0);
  float sky_fraction = 0.5 * (1.0 + clamp(dot(n, up), -1.0, 1.0));
  vec3 sky = SkyIrradianceLut(max(h, 0.0), clamp(b_sun / radius, -1.0, 1.0));
  return albedo / kPi * sun_irradiance.rgb * (sun * direct + sky * sky_fraction);
}

vec3 SurfaceRadiance(vec3 albedo, float h, float r, float b_sun, vec3 n, vec3 up) {
  return SurfaceRadianceShadowed(albedo, h, r, b_sun, n, up, 1.0);
}

// A view ray the march does not cut short: it ends at the top of the atmosphere or the ground.
const float kNoLimit = 3.0e38;

// The view direction of the pixel at gl_FragCoord `frag`, equirect (samples.z == 1) or perspective.
vec3 ViewDirection(vec2 frag) {
  if (samples.z == 1) {
    // Equirect: column i azimuth -180 + 360 (i + 0.5) / W; row j from the top elevation
    // 90 - 180 (j + 0.5) / H, i.e. -90 + 180 y / H for gl_FragCoord.y counted from the bottom.
    float azimuth = radians(-180.0 + 360.0 * frag.x / viewport.x);
    float elevation = radians(-90.0 + 180.0 * frag.y / viewport.y);
    return vec3(cos(elevation) * sin(azimuth), sin(elevation), -cos(elevation) * cos(azimuth));
  }
  vec2 ndc = 2.0 * frag / viewport.xy - 1.0;
  return normalize(camera_forward.xyz + ndc.x * camera_right.xyz + ndc.y * camera_up.xyz);
}

// Radiance above this is clamped; non-finite and negative values become 0, so every pixel is finite.
const float kMaxRadiance = 1e30;

float Sanitize(float v) { return v >= 0.0 && v <= kMaxRadiance ? v : (v > kMaxRadiance ? kMaxRadiance : 0.0); }

vec4 SanitizedColor(vec3 radiance) {
  return vec4(Sanitize(radiance.r), Sanitize(radiance.g), Sanitize(radiance.b), 1.0);
}
