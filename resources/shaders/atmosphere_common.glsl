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
  vec4 ground_albedo;          // rgb: the planet's ground and terrain albedo (unitless); w: ambient fraction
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
  // Segment boundaries L (k / M)^2: the densest air is at the start, by the sample point.
  float length_km = max(top_t1, 0.0);
  float m = float(samples.y);
  float previous = 0.0;
  vec3 depth = vec3(0.0);
  for (int i = 0; i < samples.y; ++i) {
    float v = float(i + 1) / m;
    float next = length_km * v * v;
    depth += Extinction(Densities(AltitudeAlong(h, r, b, 0.5 * (previous + next)))) * (next - previous);
    previous = next;
  }
  return exp(-depth);
#else
  // LIGHT_MARCH off (light_samples = 0): the sun path is treated as unattenuated. A cheap
  // approximation that is wrong at sunset; only the planet's shadow is kept.
  return vec3(1.0);
#endif
}

// (1 - exp(-sigma dt)) / sigma: the analytic integral of a segment with constant extinction
// (Hillaire 2015, "Physically based and unified volumetric rendering"), bounded for any optical
// depth; a series where sigma dt is small, since 1 - exp(-x) cancels in float there.
vec3 SegmentIntegral(vec3 sigma, float dt) {
  vec3 x = sigma * dt;
  vec3 series = dt * (1.0 - x * (0.5 - x / 6.0));
  vec3 exact = (1.0 - exp(-x)) / max(sigma, vec3(1e-30));
  return mix(exact, series, lessThan(x, vec3(1e-2)));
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

// What the view march returns: in-scattered radiance per unit of sun irradiance, the transmittance
// from the camera to the segment's end, whether the ray ends on the planet's sphere, and where the
// segment ends (km along the ray; 0 when the ray misses the atmosphere).
struct ViewMarch {
  vec3 inscatter;
  vec3 transmittance;
  bool hits_ground;
  float t_end;
};

// Single scattering along the unit view direction d from the camera, up to t_limit km (the terrain's
// distance, or a huge value for the open sky), stopped by the top of the atmosphere and the ground.
// Segment boundaries t_begin + L (k / N)^2 from a camera inside the atmosphere, where the densest air
// is near the camera; uniform from a camera in space. Each segment is integrated analytically at its
// midpoint (SegmentIntegral), with the planet's shadow and the light march toward the sun there.
ViewMarch MarchView(vec3 d, float t_limit) {
  vec3 s = sun_direction.xyz;
  vec3 oc = camera_from_center_km.xyz;
  float r0 = camera_from_center_km.w;
  float h0 = planet.w;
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
  vec3 depth = vec3(0.0);  // optical depth from the camera (or the atmosphere's entry) so far
  float top_t0;
  float top_t1;
  if (SolveSphere(b, (h0 - top_height) * (r0 + ground_radius + top_height), top_t0, top_t1) && top_t1 > 0.0) {
    float t_begin = max(top_t0, 0.0);
    float t_end = top_t1;
    float ground_t0;
    float ground_t1;
    if (b < 0.0 && SolveSphere(b, h0 * (r0 + ground_radius), ground_t0, ground_t1)) {
      march.hits_ground = true;
      t_end = min(t_end, max(ground_t0, 0.0));
    }
    t_end = min(t_end, t_limit);
    march.t_end = max(t_end, 0.0);
    // The samples go where the light is scattered: within the scattering layer (ScatteringLayerTop)
    // when it is thinner than the atmosphere; the ray's parts outside it only attenuate (ozone).
    float march_begin = t_begin;
    float march_end = t_end;
    bool quadratic = top_t0 <= 0.0;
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
      float length_km = march_end - march_begin;
      float n = float(samples.x);
      float previous = 0.0;
      for (int i = 0; i < samples.x; ++i) {
        float u = float(i + 1) / n;
        float next = length_km * (quadratic ? u * u : u);
        float dt = next - previous;
        float t = march_begin + 0.5 * (previous + next);
        previous = next;
        float w = t * (t + 2.0 * b);
        float r = sqrt(max(r0 * r0 + w, 0.0));
        float h = max(h0 + w / max(r + r0, 1e-30), 0.0);
        vec3 densities = Densities(h);
        vec3 sigma = Extinction(densities);
        float b_sun = b_sun0 + t * d_dot_s;
        vec3 sun = SunTransmittance(h, max(r, ground_radius), b_sun);
        vec3 source = (rayleigh * densities.x + mie * densities.y) * sun;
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

// Radiance leaving a Lambertian surface point (per unit of sun irradiance times sun_irradiance):
// albedo / pi x E x T_sun x (max(0, N.L) + ambient), T_sun the transmittance to the sun from the point
// (0 in the planet's shadow). The ambient term stands in for the sky's irradiance: a fixed fraction
// (ground_albedo.w) of the sun's irradiance times the same T_sun, weighted by the visible fraction
// (1 + N.up) / 2 of the sky hemisphere. No self-shadowing of the terrain. h, r: the point's altitude
// and radius (km); b_sun = dot(point - centre, sun); n: unit normal; up: unit radial direction.
vec3 SurfaceRadiance(vec3 albedo, float h, float r, float b_sun, vec3 n, vec3 up) {
  vec3 sun = SunTransmittance(max(h, 0.0), max(r, planet.x), b_sun);
  float direct = max(dot(n, sun_direction.xyz), 0.0);
  float ambient = ground_albedo.w * 0.5 * (1.0 + clamp(dot(n, up), -1.0, 1.0));
  return albedo / kPi * sun_irradiance.rgb * sun * (direct + ambient);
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
