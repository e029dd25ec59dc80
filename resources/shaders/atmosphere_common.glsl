// Atmosphere parameters (the SkyParams block, mirrored by sky::render::SkyParams in
// renderer/sky_params.h), densities, phase functions and stable ray–sphere roots for the sky passes.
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
  float mie = exp(-h / max(mie_scattering.w, 1e-30));
  float ozone = max(0.0, 1.0 - abs(h - ozone_absorption.w) / max(planet.z, 1e-30));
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
