// Sky pass: single scattering by raymarching each pixel's view ray (view_samples segments, each
// with a march of light_samples toward the sun), plus the sun disk; linear radiance out.
out vec4 frag_color;

// Radiance above this is clamped; non-finite and negative values become 0, so every pixel is finite.
const float kMaxRadiance = 1e30;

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

// Transmittance from a point at altitude h and radius r toward the sun, b = dot(point - centre, sun);
// 0 in the planet's shadow.
vec3 SunTransmittance(float h, float r, float b) {
  float ground_t0;
  float ground_t1;
  if (b < 0.0 && SolveSphere(b, h * (r + planet.x), ground_t0, ground_t1)) return vec3(0.0);
#ifdef LIGHT_MARCH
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

float Sanitize(float v) { return v >= 0.0 && v <= kMaxRadiance ? v : (v > kMaxRadiance ? kMaxRadiance : 0.0); }

void main() {
  vec3 d = ViewDirection(gl_FragCoord.xy);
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
  vec3 mie = mie_scattering.rgb * MiePhase(cos_theta, g);

  vec3 radiance = vec3(0.0);
  vec3 depth = vec3(0.0);  // optical depth from the camera (or the atmosphere's entry) so far
  bool hits_ground = false;
  float top_t0;
  float top_t1;
  if (SolveSphere(b, (h0 - top_height) * (r0 + ground_radius + top_height), top_t0, top_t1) && top_t1 > 0.0) {
    float t_begin = max(top_t0, 0.0);
    float t_end = top_t1;
    float ground_t0;
    float ground_t1;
    if (b < 0.0 && SolveSphere(b, h0 * (r0 + ground_radius), ground_t0, ground_t1)) {
      hits_ground = true;
      t_end = min(t_end, max(ground_t0, 0.0));
    }
    if (t_end > t_begin) {
      // Segment boundaries t_begin + L (k / N)^2 from a camera inside the atmosphere, where the
      // densest air is near the camera; uniform from a camera in space.
      float length_km = t_end - t_begin;
      float n = float(samples.x);
      bool quadratic = top_t0 <= 0.0;
      float previous = 0.0;
      for (int i = 0; i < samples.x; ++i) {
        float u = float(i + 1) / n;
        float next = length_km * (quadratic ? u * u : u);
        float dt = next - previous;
        float t = t_begin + 0.5 * (previous + next);
        previous = next;
        float w = t * (t + 2.0 * b);
        float r = sqrt(max(r0 * r0 + w, 0.0));
        float h = max(h0 + w / max(r + r0, 1e-30), 0.0);
        vec3 densities = Densities(h);
        vec3 sigma = Extinction(densities);
        vec3 sun = SunTransmittance(h, max(r, ground_radius), b_sun0 + t * d_dot_s);
        vec3 source = (rayleigh * densities.x + mie * densities.y) * sun;
        radiance += exp(-depth) * source * SegmentIntegral(sigma, dt);
        depth += sigma * dt;
      }
    }
  }
  radiance *= sun_irradiance.rgb;
  if (samples.w != 0 && !hits_ground && d_dot_s >= sun_direction.w) {
    radiance += sun_irradiance.rgb * sun_irradiance.w * exp(-depth);
  }
  frag_color = vec4(Sanitize(radiance.r), Sanitize(radiance.g), Sanitize(radiance.b), 1.0);
}
