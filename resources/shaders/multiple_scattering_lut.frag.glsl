// Multiple-scattering LUT pass (Hillaire 2020, section 5.5): per texel (altitude, cos sun zenith), the
// second-order light L_2 arriving at the point from 64 directions (isotropic phase, sun light through the
// transmittance LUT, the Lambertian ground lit by the sun and the sky) and the transfer f_ms of an isotropic unit light, and
// Psi_ms = L_2 / (1 - f_ms): the sum of every order as a geometric series.
//
// Psi_ms is linear in the ground's sky light E_sky (the sky irradiance LUT's ground row): Psi_ms = Psi_sun +
// G[E_sky] / (1 - f_ms), G the sum over the ground-hitting directions of T(point -> ground) E_sky albedo / pi.
// The full pass writes Psi_ms, Psi_sun (the ground lit by the sun alone) and 1 / (1 - f_ms); the
// interreflection's rounds (docs/conventions.md, "Light on the ground") run the GROUND_UPDATE variant, which
// takes Psi_sun and 1 / (1 - f_ms) from the full pass and sums only G, each ground point's transmittance from
// the transmittance LUT (the full pass marches it: they agree to the march's accuracy).
layout(location = 0) out vec4 frag_color;     // multiple_scattering_lut: Psi_ms
layout(location = 1) out vec4 frag_sun;       // multiple_scattering_sun: Psi_ms without the ground's sky light
layout(location = 2) out vec4 frag_transfer;  // multiple_scattering_transfer: 1 / (1 - f_ms)
#ifdef GROUND_UPDATE
uniform sampler2D multiple_scattering_sun;
uniform sampler2D multiple_scattering_transfer;
#endif

const int kDirectionsPerAxis = 8;  // 8 x 8 = 64 directions, uniform over the sphere
const int kSteps = 20;             // segments per direction
// f_ms is clamped to this per channel so 1 / (1 - f_ms) stays <= 100 under extreme coefficients
// (references.md pitfalls).
const float kMaxTransfer = 0.99;

void main() {
  vec2 texel = floor(gl_FragCoord.xy + lut_texel_offset.xy);
  vec2 unit = UnitRangeOfTexel(texel, lut_size.xy);
  float mu_s = 2.0 * unit.x - 1.0;
  float h = unit.y * planet.y;
  float ground = planet.x;
  float top = planet.y;
  float r = ground + h;
  vec3 sun = vec3(sqrt(max(1.0 - mu_s * mu_s, 0.0)), mu_s, 0.0);
  const float kIsotropicPhase = 1.0 / (4.0 * kPi);
  // Every air and ground these rays meet is in the planet's shadow, and the ground's sky light is 0 there
  // (the sky irradiance pass's own bound, 2 chords from the ground): L_2 = 0, but for what the LUTs'
  // bilinear filters carry across their bounds (at most 1e-10 of the sun's irradiance, docs/conventions.md).
  if (acos(clamp(mu_s, -1.0, 1.0)) > 0.5 * kPi + ShadowReach(3.0)) {
    frag_color = vec4(0.0, 0.0, 0.0, 1.0);
    frag_sun = vec4(0.0, 0.0, 0.0, 1.0);
    frag_transfer = vec4(1.0);
    return;
  }
  float count = float(kDirectionsPerAxis * kDirectionsPerAxis);
#ifdef GROUND_UPDATE
  vec3 psi_sun = texelFetch(multiple_scattering_sun, ivec2(texel), 0).rgb;
  vec3 gain = texelFetch(multiple_scattering_transfer, ivec2(texel), 0).rgb;
  vec3 sky_light = vec3(0.0);
  // The full pass's directions that hit the ground (cos zenith < 0: the lower half of j).
  for (int i = 0; i < kDirectionsPerAxis; ++i) {
    for (int j = kDirectionsPerAxis / 2; j < kDirectionsPerAxis; ++j) {
      float phi = 2.0 * kPi * (float(i) + 0.5) / float(kDirectionsPerAxis);
      float cos_z = 1.0 - 2.0 * (float(j) + 0.5) / float(kDirectionsPerAxis);
      float sin_z = sqrt(max(1.0 - cos_z * cos_z, 0.0));
      vec3 d = vec3(sin_z * cos(phi), cos_z, sin_z * sin(phi));
      float b = r * cos_z;
      float g0;
      float g1;
      if (!(b < 0.0 && SolveSphere(b, h * (r + ground), g0, g1))) continue;
      float t_ground = max(g0, 0.0);
      float b_sun = r * mu_s + t_ground * dot(d, sun);
      float ground_mu_s = clamp(b_sun / ground, -1.0, 1.0);
      sky_light += TransmittanceAlongLut(h, r, cos_z, t_ground, true) * SkyIrradianceLut(0.0, ground_mu_s) *
                   ground_albedo.rgb / kPi;
    }
  }
  frag_color = vec4(psi_sun + sky_light / count * gain, 1.0);
  frag_sun = vec4(psi_sun, 1.0);
  frag_transfer = vec4(gain, 1.0);
#else

  vec3 light_sum = vec3(0.0);
  vec3 sky_light_sum = vec3(0.0);  // the ground's sky light, apart from light_sum
  vec3 transfer_sum = vec3(0.0);
  for (int i = 0; i < kDirectionsPerAxis; ++i) {
    for (int j = 0; j < kDirectionsPerAxis; ++j) {
      // Stratified uniform directions: azimuth uniform, cos zenith uniform in [-1, 1].
      float phi = 2.0 * kPi * (float(i) + 0.5) / float(kDirectionsPerAxis);
      float cos_z = 1.0 - 2.0 * (float(j) + 0.5) / float(kDirectionsPerAxis);
      float sin_z = sqrt(max(1.0 - cos_z * cos_z, 0.0));
      vec3 d = vec3(sin_z * cos(phi), cos_z, sin_z * sin(phi));
      float b = r * cos_z;
      float d_dot_s = dot(d, sun);
      float t0;
      float t1;
      SolveSphere(b, (h - top) * (r + ground + top), t0, t1);
      float t_end = max(t1, 0.0);
      float g0;
      float g1;
      bool hits_ground = b < 0.0 && SolveSphere(b, h * (r + ground), g0, g1);
      if (hits_ground) t_end = min(t_end, max(g0, 0.0));
      float dt = t_end / float(kSteps);
      vec3 depth = vec3(0.0);
      vec3 light = vec3(0.0);
      vec3 transfer = vec3(0.0);
      for (int k = 0; k < kSteps; ++k) {
        float t = (float(k) + 0.5) * dt;
        float h_t = max(AltitudeAlong(h, r, b, t), 0.0);
        vec3 densities = Densities(h_t);
        vec3 sigma_t = Extinction(densities);
        vec3 sigma_s = rayleigh_scattering.rgb * densities.x + mie_scattering.rgb * densities.y;
        vec3 sun_t = SunTransmittance(h_t, ground + h_t, r * mu_s + t * d_dot_s);
        // Each segment integrated analytically (Hillaire 2015), bounded for any optical depth.
        vec3 segment = exp(-depth) * SegmentIntegral(sigma_t, dt);
        light += segment * sigma_s * sun_t * kIsotropicPhase;
        transfer += segment * sigma_s;
        depth += sigma_t * dt;
      }
      if (hits_ground) {
        // The ground point's normal is its radial direction; Lambertian, lit by the sun through the LUT
        // and by the sky (the irradiance LUT of the previous round, zero in the first: the renderer runs
        // this pass and the irradiance pass in turn, docs/conventions.md "Light on the ground").
        float b_sun = r * mu_s + t_end * d_dot_s;
        float ground_mu_s = clamp(b_sun / ground, -1.0, 1.0);
        vec3 to_ground = exp(-depth) * ground_albedo.rgb / kPi;
        light += to_ground * SunTransmittance(0.0, ground, b_sun) * max(ground_mu_s, 0.0);
        sky_light_sum += to_ground * SkyIrradianceLut(0.0, ground_mu_s);
      }
      light_sum += light;
      transfer_sum += transfer;
    }
  }
  // Integrals over the sphere with the isotropic phase: (4 pi / 64) x sum x 1 / (4 pi) = the mean.
  vec3 f_ms = min(transfer_sum / count, vec3(kMaxTransfer));
  vec3 gain = 1.0 / (1.0 - f_ms);
  frag_color = vec4((light_sum + sky_light_sum) / count * gain, 1.0);
  frag_sun = vec4(light_sum / count * gain, 1.0);
  frag_transfer = vec4(gain, 1.0);
#endif
}
