// Sky irradiance LUT pass (Bruneton 2017, section 4: the irradiance texture; docs/conventions.md, "Light on
// the ground"): per texel (cos sun zenith mu_s, altitude h = H y^2), the irradiance on a horizontal
// surface from the sky over its upper hemisphere, per unit of sun irradiance: each direction's view march
// (MarchFrom: single scattering, and every higher order through the multiple-scattering LUT with
// MULTIPLE_SCATTERING), weighted by cos(zenith). The directions are those of the CPU table
// (renderer/core/sky_irradiance.cpp): a frame around the sun (angle gamma from it, azimuth psi about it),
// so the Mie peak is one smooth variable, pieces of gamma that end where the visible part of a circle around
// the sun changes form, Gauss–Legendre points on each (lut_common.glsl's rules: here 4 x 4, 3 x 3 and 2 x 2
// on the pieces nearest the sun; 8 x 8 in the CPU table), crowded at the kinks.
out vec4 frag_color;

// Points per piece of gamma and over psi: 2 x 2 on the pieces that end within kSmallPieceEnd of the sun (the
// Mie peak's two smallest, [0, 0.02] and [0.02, 0.08] rad), 3 x 3 on the next ([0.08, 0.25]), 4 x 4 on the
// wider ones, and on any piece narrower than the Mie peak's width 1 - |g| over kPeakWidthsSmall (2 x 2) or
// kPeakWidthsMid (3 x 3): at the default g 0.8 exactly the three pieces above, at g 0.95 only the first,
// at g 0.999 (a peak 0.001 rad wide) none. Over so small a circle the sky's radiance times cos(zenith) is
// smooth in gamma and psi while the phase function is; the far pieces hold the horizon, where it is not.
// Measured against the CPU table's nodes (tests/renderer/sky_irradiance_lut_test.cpp): the same median
// 0.348 % and max 1.448 % as 4 x 4 on every piece; 3 x 3 up to 0.7 rad gave 0.392 % / 1.578 %, 3 points over
// psi on every piece 0.666 % / 2.094 %, 12 march segments 0.670 % / 2.153 %. From 80-112 directions a texel
// to 49-81 at g 0.8 (docs/performance.md). (Without the peak's bound, the stability suite's g 0.999 case read
// 0.0695 % RMSE with the raymarch at 128 x 32 against its documented 0.0284 %:
// tests/cli/data/stability_documented.csv.)
const float kSmallPieceEnd = 0.081;
const float kMidPieceEnd = 0.26;
const float kPeakWidthsSmall = 0.405;  // 0.081 at g 0.8
const float kPeakWidthsMid = 1.3;      // 0.26 at g 0.8
const int kIrradianceSegments = 16;  // view-march segments per direction
const int kMaxPieces = 8;  // 1 + the 7 candidate edges

void main() {
  vec2 unit = UnitRangeOfTexel(gl_FragCoord.xy + lut_texel_offset.xy, lut_size.xy);
  float mu_s = 2.0 * unit.x - 1.0;
  float h = min(planet.y, kSkyIrradianceTopKm) * unit.y * unit.y;
  float r = planet.x + h;
  float sin_s = sqrt(max(1.0 - mu_s * mu_s, 0.0));
  vec3 sun = vec3(sin_s, mu_s, 0.0);
  vec3 e1 = sin_s > 1e-6 ? vec3(-mu_s, sin_s, 0.0) : vec3(1.0, 0.0, 0.0);
  vec3 e2 = vec3(0.0, 0.0, 1.0);
  MarchOrigin origin = MarchOrigin(vec3(0.0, r, 0.0), r, h, sun);
  // All the air the upper hemisphere sees is in the planet's shadow (ShadowReach): no single scattering.
  // The higher orders left out there (through the multiple-scattering LUT) were at most 9e-11 of the sun's
  // irradiance, 5e-10 of the noon value, on the default Earth (docs/conventions.md, "Light on the ground").
  if (acos(clamp(mu_s, -1.0, 1.0)) > 0.5 * kPi + ShadowReach(2.0)) {
    frag_color = vec4(0.0, 0.0, 0.0, 1.0);
    return;
  }

  // The pieces of gamma: the visible range [first, last], the Mie peak's edges, and the kink of psi_max.
  float theta_s = acos(clamp(mu_s, -1.0, 1.0));
  float half_pi = 0.5 * kPi;
  float first = max(0.0, theta_s - half_pi);
  float last = min(kPi, theta_s + half_pi);
  float kink_a = abs(half_pi - theta_s);
  float kink_b = 3.0 * half_pi - theta_s;
  float candidates[7] = float[7](0.02, 0.08, 0.25, 0.7, 1.6, kink_a, kink_b);
  float edges[kMaxPieces + 1];
  edges[0] = first;
  int count = 1;
  for (int k = 0; k < 7; ++k) {
    float e = candidates[k];
    if (!(e > first && e < last)) continue;
    // Insertion into the sorted edges[1, count).
    int at = count;
    while (at > 1 && edges[at - 1] > e) {
      edges[at] = edges[at - 1];
      --at;
    }
    edges[at] = e;
    ++count;
  }
  edges[count] = last;

#ifdef NO_MIE
  float peak_width = 1.0;
#else
  float peak_width = 1.0 - abs(mie_extinction.w);
#endif
  float small_end = min(kSmallPieceEnd, kPeakWidthsSmall * peak_width);
  float mid_end = min(kMidPieceEnd, kPeakWidthsMid * peak_width);
  float e1_up = e1.y;
  vec3 irradiance = vec3(0.0);
  for (int piece = 0; piece < count; ++piece) {
    float a = edges[piece];
    float b = edges[piece + 1];
    // Points crowd at an end where psi_max has a square-root kink (the CPU table's IntegrateCrowded).
    bool crowd_a = (piece == 0 && first > 0.0) || a == kink_a || a == kink_b;
    bool crowd_b = (piece == count - 1 && last < kPi) || b == kink_a || b == kink_b;
    int points = b <= small_end ? 2 : (b <= mid_end ? 3 : 4);
    int start = RuleStart(points);
    for (int i = start; i < start + points; ++i) {
      float u = 0.5 * (kRuleX[i] + 1.0);
      float w = u;
      float dw = 1.0;
      if (crowd_a && crowd_b) {
        w = 0.5 * (1.0 - cos(kPi * u));
        dw = half_pi * sin(kPi * u);
      } else if (crowd_a) {
        w = 1.0 - cos(half_pi * u);
        dw = half_pi * sin(half_pi * u);
      } else if (crowd_b) {
        w = sin(half_pi * u);
        dw = half_pi * cos(half_pi * u);
      }
      float gamma = a + (b - a) * w;
      float cos_g = cos(gamma);
      float sin_g = sin(gamma);
      float psi_max;
      if (cos(gamma + theta_s) >= 0.0) {
        psi_max = kPi;
      } else if (sin_g * e1_up < 1e-7) {
        psi_max = cos_g * mu_s > 0.0 ? kPi : 0.0;
      } else {
        psi_max = acos(clamp(-cos_g * mu_s / (sin_g * e1_up), -1.0, 1.0));
      }
      vec3 circle = vec3(0.0);
      for (int j = start; j < start + points; ++j) {
        float psi = 0.5 * psi_max * (kRuleX[j] + 1.0);
        vec3 d = normalize(cos_g * sun + sin_g * (cos(psi) * e1 + sin(psi) * e2));
        float cos_theta = d.y;
        if (!(cos_theta > 0.0)) continue;
        ViewMarch march = MarchFrom(origin, d, kNoLimit, kIrradianceSegments, true);
        circle += kRuleW[j] * march.inscatter * cos_theta;
      }
      // E = int sin(gamma) 2 int_0^psi_max cos(theta) L dpsi dgamma.
      irradiance += kRuleW[i] * 0.5 * (b - a) * dw * 2.0 * sin_g * 0.5 * psi_max * circle;
    }
  }
  frag_color = vec4(irradiance, 1.0);
}
