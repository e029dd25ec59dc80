// The LUT method's parameterizations and lookups (Hillaire 2020, "A Scalable and Production Ready Sky
// and Atmosphere Rendering Technique"; transmittance after Bruneton 2017): transmittance, multiple
// scattering, sky view and aerial perspective. Follows atmosphere_common.glsl in every LUT program.
uniform sampler2D transmittance_lut;        // rgb: transmittance to the top of the atmosphere
uniform sampler2D multiple_scattering_lut;  // rgb: Psi_ms (1/sr per unit of sun irradiance)
uniform sampler2D sky_view_lut;             // rgb: in-scattered radiance per unit of sun irradiance
uniform sampler3D aerial_inscatter;         // rgb: in-scattered radiance camera -> froxel
uniform sampler3D aerial_transmittance;     // rgb: transmittance camera -> froxel
uniform sampler3D aerial_shaft_loss;        // rgb: single scattering camera -> froxel that the terrain's shadow
                                            // takes out (TERRAIN_SHAFTS; 0 without)

// Writer passes: the size (texels: x, y, z) of the LUT they fill; a 3D one is drawn as an atlas of its
// slices, lut_size.w slices a row (renderer/sky_renderer.cpp, DrawLutPass).
uniform vec4 lut_size;
// A 2D LUT drawn in blocks, each in its own tile of an atlas (the multiple-scattering and sky irradiance
// LUTs, DrawLutPass): the offset (texels, xy) from a fragment's window position to the texel it fills.
uniform vec4 lut_texel_offset;

// Gauss–Legendre rules on [-1, 1], 2, 3 and 4 points (the sky irradiance and transmittance passes): nodes
// and weights of rule n at [RuleStart(n), + n).
const float kRuleX[9] = float[9](-0.5773502692, 0.5773502692, -0.7745966692, 0.0, 0.7745966692, -0.8611363116,
                                 -0.3399810436, 0.3399810436, 0.8611363116);
const float kRuleW[9] = float[9](1.0, 1.0, 0.5555555556, 0.8888888889, 0.5555555556, 0.3478548451, 0.6521451549,
                                 0.6521451549, 0.3478548451);
int RuleStart(int n) { return n == 2 ? 0 : (n == 3 ? 2 : 5); }

// How far (radians) the sun can sink below 90 degrees of zenith angle at a point and still light air that a
// writer pass's rays from there meet, for `hops` chords: air at radius r is lit while the sun's zenith
// angle there is below 90 deg + acos(R / r) <= 90 deg + A, A = acos(R / (R + top)), and a ray from a point of
// the atmosphere leaves it within 2A of arc (a ray that rises from a surface within A). The sky irradiance
// pass's single scattering is exactly 0 beyond 2A, the multiple-scattering LUT's second order beyond 3A
// (docs/conventions.md, "Light on the ground"); the passes skip those texels.
float ShadowReach(float hops) {
  float top = planet.y;
  float radius = planet.x;
  return hops * atan(sqrt(top * (2.0 * radius + top)), radius);
}

// The unit-range value a writer pass's texel holds, the inverse of TextureCoordFromUnitRange
// (atmosphere_common.glsl): texel centre i of n -> i / (n - 1).
vec2 UnitRangeOfTexel(vec2 frag, vec2 n) { return floor(frag) / max(n - 1.0, vec2(1.0)); }

// Ratio num / den per channel, capped at 1 and 0 where den is 0 (a path with no light through it):
// transmittance between two points from two LUT values (references.md pitfalls).
vec3 CappedRatio(vec3 num, vec3 den) {
  return vec3(den.r > 0.0 ? min(num.r / den.r, 1.0) : 0.0, den.g > 0.0 ? min(num.g / den.g, 1.0) : 0.0,
              den.b > 0.0 ? min(num.b / den.b, 1.0) : 0.0);
}

// ---- Transmittance LUT: Bruneton 2017, section 4 (GetTransmittanceTextureUvFromRMu). x_r = rho / H,
// rho the distance to the horizon from radius r, H that from the top; x_mu = (d - d_min) / (d_max - d_min),
// d the distance to the top along mu, d_min = top - h (zenith), d_max = rho + H (the horizon). Only rays
// that do not hit the ground are stored. rho^2 = h (h + 2R) and H^2 - rho^2 = (top - h)(top + h + 2R)
// keep float from cancelling r^2 - R^2.
vec2 TransmittanceUv(float h, float mu) {
  float ground = planet.x;
  float top = planet.y;
  h = clamp(h, 0.0, top);
  float r = ground + h;
  float big_h = sqrt(top * (top + 2.0 * ground));
  float rho = sqrt(max(h * (h + 2.0 * ground), 0.0));
  float t0;
  float t1;
  SolveSphere(r * mu, (h - top) * (r + ground + top), t0, t1);
  float d_min = top - h;
  float d_max = rho + big_h;
  float x_mu = d_max > d_min ? (max(t1, 0.0) - d_min) / (d_max - d_min) : 0.0;
  vec2 size = vec2(textureSize(transmittance_lut, 0));
  return vec2(TextureCoordFromUnitRange(clamp(x_mu, 0.0, 1.0), size.x),
              TextureCoordFromUnitRange(clamp(rho / big_h, 0.0, 1.0), size.y));
}

// The inverse, for the writer: (h, mu) of the unit-range pair (x_mu, x_r).
void TransmittanceHMu(vec2 unit, out float h, out float mu) {
  float ground = planet.x;
  float top = planet.y;
  float big_h = sqrt(top * (top + 2.0 * ground));
  float rho = big_h * unit.y;
  float r = sqrt(rho * rho + ground * ground);
  h = min(rho * rho / (r + ground), top);
  float d_min = top - h;
  float d_max = rho + big_h;
  float d = d_min + unit.x * (d_max - d_min);
  // mu = (H^2 - rho^2 - d^2) / (2 r d), Bruneton 2017, GetRMuFromTransmittanceTextureUv.
  mu = d <= 0.0 ? 1.0 : clamp(((top - h) * (top + h + 2.0 * ground) - d * d) / (2.0 * r * d), -1.0, 1.0);
}

vec3 TransmittanceToTopLut(float h, float mu) { return texture(transmittance_lut, TransmittanceUv(h, mu)).rgb; }

// Transmittance from a point (altitude h, radius r, cos zenith mu of the ray) to the point t km along the
// ray. Bruneton 2017, GetTransmittance: a ray that ends on the ground uses the reversed rays (upward
// from both ends, neither hitting the ground) T(p_t, -mu_t) / T(p, -mu); otherwise T(p, mu) / T(p_t, mu_t).
vec3 TransmittanceAlongLut(float h, float r, float mu, float t, bool ends_on_ground) {
  float h_t = max(AltitudeAlong(h, r, r * mu, t), 0.0);
  float r_t = planet.x + h_t;
  float mu_t = clamp((r * mu + t) / r_t, -1.0, 1.0);
  if (ends_on_ground) return CappedRatio(TransmittanceToTopLut(h_t, -mu_t), TransmittanceToTopLut(h, -mu));
  return CappedRatio(TransmittanceToTopLut(h, mu), TransmittanceToTopLut(h_t, mu_t));
}

// ---- Multiple-scattering LUT (Hillaire 2020, section 5.5): Psi_ms of altitude (linear over
// [0, top]) and cos sun zenith mu_s (linear over [-1, 1]), texel centres at the ends.
vec3 MultipleScatteringLut(float h, float mu_s) {
  vec2 size = vec2(textureSize(multiple_scattering_lut, 0));
  vec2 uv = vec2(TextureCoordFromUnitRange(clamp(0.5 * mu_s + 0.5, 0.0, 1.0), size.x),
                 TextureCoordFromUnitRange(clamp(h / planet.y, 0.0, 1.0), size.y));
  return texture(multiple_scattering_lut, uv).rgb;
}

// ---- Sky-view LUT (Hillaire 2020, section 5.3): the sky around the camera, in a frame of the camera's
// up and the sun's azimuth; longitude phi in [0, pi] from the sun's side (the sky is symmetric about the
// sun's vertical plane), latitude non-linear and split at the horizon. Rows [0, n/2) hold the sky above
// the horizon, zenith angle zha (1 - (1 - c)^2) for c in [0, 1] (c = 1 the horizon); rows [n/2, n) the
// rays that hit the ground, zha + beta c^2 (c = 0 the horizon, 1 the nadir), beta = asin(R / r) the
// planet's angular radius and zha = pi - beta the horizon's zenith angle. Each half maps its own texel
// centres to its ends, and a lookup stays inside its half, so sky and ground never blend.
struct SkyViewFrame {
  vec3 up;          // the camera's radial direction
  vec3 toward_sun;  // horizontal, toward the sun's azimuth (any horizontal direction with the sun at zenith)
  vec3 side;        // up x toward_sun
  float beta;       // the planet's angular radius seen from the camera (rad)
};

SkyViewFrame MakeSkyViewFrame() {
  SkyViewFrame frame;
  frame.up = camera_from_center_km.xyz / camera_from_center_km.w;
  vec3 s = sun_direction.xyz - frame.up * dot(sun_direction.xyz, frame.up);
  if (length(s) < 1e-6) {
    vec3 axis = abs(frame.up.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 0.0, 1.0);
    s = axis - frame.up * dot(axis, frame.up);
  }
  frame.toward_sun = normalize(s);
  frame.side = cross(frame.up, frame.toward_sun);
  float horizon_km = sqrt(max(planet.w * (planet.w + 2.0 * planet.x), 0.0));  // camera -> horizon
  frame.beta = acos(clamp(horizon_km / camera_from_center_km.w, 0.0, 1.0));
  return frame;
}

// Zenith angles this far inside each half keep its end rows on their side of the horizon: the row at the
// horizon from above must miss the ground, the one from below must hit it (rad).
const float kSkyViewHorizonMargin = 1e-4;

// The writer: the view direction of texel `frag` of a sky-view LUT of `size` texels.
vec3 SkyViewDirection(SkyViewFrame frame, vec2 frag, vec2 size) {
  float half_rows = floor(size.y * 0.5);
  float row = floor(frag.y);
  float zha = kPi - frame.beta;
  float zenith;
  if (row < half_rows) {
    float c = row / max(half_rows - 1.0, 1.0);
    zenith = min(zha * (1.0 - (1.0 - c) * (1.0 - c)), zha - kSkyViewHorizonMargin);
  } else {
    float c = (row - half_rows) / max(size.y - half_rows - 1.0, 1.0);
    zenith = max(zha + frame.beta * c * c, zha + kSkyViewHorizonMargin);
  }
  float u = floor(frag.x) / max(size.x - 1.0, 1.0);
  float phi = kPi * u * u;  // Hillaire 2020: texels concentrated on the sun's side
  return frame.up * cos(zenith) + sin(zenith) * (cos(phi) * frame.toward_sun + sin(phi) * frame.side);
}

// The lookup: the LUT coordinates of unit direction d; hits_ground picks the half (the same test as
// MarchView's, so the half always agrees with the ray's geometry).
vec2 SkyViewUv(SkyViewFrame frame, vec3 d, bool hits_ground) {
  vec2 size = vec2(textureSize(sky_view_lut, 0));
  float half_rows = floor(size.y * 0.5);
  float zha = kPi - frame.beta;
  float zenith = acos(clamp(dot(d, frame.up), -1.0, 1.0));
  float row;
  if (!hits_ground) {
    float c = 1.0 - sqrt(max(1.0 - zenith / zha, 0.0));
    row = clamp(c, 0.0, 1.0) * (half_rows - 1.0);
  } else {
    float c = sqrt(max(zenith - zha, 0.0) / max(frame.beta, 1e-30));
    row = half_rows + clamp(c, 0.0, 1.0) * (size.y - half_rows - 1.0);
  }
  vec3 horizontal = d - frame.up * dot(d, frame.up);
  float len = length(horizontal);
  float cos_phi = len > 1e-7 ? dot(horizontal, frame.toward_sun) / len : 1.0;
  float u = sqrt(acos(clamp(cos_phi, -1.0, 1.0)) / kPi);
  return vec2((u * (size.x - 1.0) + 0.5) / size.x, (row + 0.5) / size.y);
}

// ---- Aerial-perspective volume (Hillaire 2020, section 5.4): froxels of the perspective camera, x and y
// the screen's [0, 1] with texel centres at the edges, slice k (of n) at distance D ((k + 1) / n)^2,
// D = lut_params.x: slices concentrated near the camera.
float AerialSliceDistance(float slice, float n) {
  float s = (slice + 1.0) / n;
  return lut_params.x * s * s;
}
