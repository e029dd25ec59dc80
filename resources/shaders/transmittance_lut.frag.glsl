// Transmittance LUT pass: per texel (h, mu) of Bruneton's parameterization (lut_common.glsl), the
// transmittance along the ray to the top of the atmosphere, exp(-optical depth), summed over segments.
out vec4 frag_color;

// Midpoint segments per piece of the ray: one piece from the lowest point upward, and for a ray that
// descends first one more from the start down to its lowest point (perigee), each with boundaries dense
// near the lowest point, where the air is densest. 16: the optical depth within 1.7e-6 (median) and 3.6e-4
// (max, the fog layer) of the CPU reference's (tests/renderer/lut_test.cpp,
// TransmittanceLutMatchesTheReference), the pass 2.6 ms of a cold frame on llvmpipe (64 steps with the ozone
// in them: 1.8e-5, 10 ms).
const int kStepsPerPiece = 16;

// Optical depth over [a, b] km along the ray (altitude h, radius r, b_ray = r mu), segment boundaries
// dense near a (dense_at_a) or near b; each segment's extinction from its mean densities
// (MeanDensities, atmosphere_common.glsl: exponential across the step), so a segment across a thin,
// dense layer keeps its optical depth. The altitude is monotone on each piece (split at the perigee).
vec3 PieceDepth(float h, float r, float b_ray, float a, float b, bool dense_at_a) {
  vec3 depth = vec3(0.0);
  float length_km = b - a;
  float previous = dense_at_a ? a : b;
  float h_previous = max(AltitudeAlong(h, r, b_ray, previous), 0.0);
  for (int i = 0; i < kStepsPerPiece; ++i) {
    float v = float(i + 1) / float(kStepsPerPiece);
    float next = dense_at_a ? a + length_km * v * v : b - length_km * v * v;
    float h_next = max(AltitudeAlong(h, r, b_ray, next), 0.0);
    float h_mid = max(AltitudeAlong(h, r, b_ray, 0.5 * (previous + next)), 0.0);
    // Rayleigh and Mie: the ozone's tent is integrated apart (OzoneDepth).
    depth += Extinction(MeanDensitiesWithoutOzone(h_previous, h_mid, h_next)) * abs(next - previous);
    previous = next;
    h_previous = h_next;
  }
  return depth;
}

// The ozone tent's integral (km, per unit of its peak absorption) over [a, b] km along the ray, on which the
// altitude is monotone. The tent is linear in the altitude between its corners (peak - width, peak, peak +
// width), so the piece is cut where the ray crosses them and each part integrated by 4-point Gauss–Legendre:
// exact but for the altitude's curvature along a part, where Simpson's rule across a corner inside a step
// had been the LUT's largest error (2e-3 of the optical depth at 32 steps).

float OzoneDepth(float h, float r, float b_ray, float a, float b) {
#ifdef NO_OZONE
  return 0.0;
#else
  float width = max(planet.z, 1e-30);
  float peak = ozone_absorption.w;
  float ha = AltitudeAlong(h, r, b_ray, a);
  float hb = AltitudeAlong(h, r, b_ray, b);
  bool rising = hb >= ha;
  float low = min(ha, hb);
  float high = max(ha, hb);
  // Where the ray crosses each corner's altitude c within [a, b]: a root of |o + t d| = R + c, the later
  // one on a rising piece; a corner outside the piece's altitudes sits at the end on its side.
  float cuts[3];
  for (int k = 0; k < 3; ++k) {
    float c = peak + float(k - 1) * width;
    float t0;
    float t1;
    bool crosses = c > low && c < high && SolveSphere(b_ray, (h - c) * (r + planet.x + c), t0, t1);
    float root = clamp(rising ? t1 : t0, a, b);
    cuts[k] = crosses ? root : ((c <= low) == rising ? a : b);
  }
  // Sorted along the ray (three values: min, median, max).
  float first = min(min(cuts[0], cuts[1]), cuts[2]);
  float last = max(max(cuts[0], cuts[1]), cuts[2]);
  float middle = cuts[0] + cuts[1] + cuts[2] - first - last;
  float bounds[5] = float[5](a, first, middle, last, b);
  float depth = 0.0;
  int start = RuleStart(4);
  for (int part = 0; part < 4; ++part) {
    float half_length = 0.5 * (bounds[part + 1] - bounds[part]);
    float centre = bounds[part] + half_length;
    for (int i = start; i < start + 4; ++i) {
      float altitude = AltitudeAlong(h, r, b_ray, centre + half_length * kRuleX[i]);
      depth += kRuleW[i] * half_length * max(0.0, 1.0 - abs(altitude - peak) / width);
    }
  }
  return depth;
#endif
}

void main() {
  float h;
  float mu;
  TransmittanceHMu(UnitRangeOfTexel(gl_FragCoord.xy, lut_size.xy), h, mu);
  float r = planet.x + h;
  float b_ray = r * mu;
  float t0;
  float t1;
  SolveSphere(b_ray, (h - planet.y) * (r + planet.x + planet.y), t0, t1);
  float t_top = max(t1, 0.0);
  float t_low = clamp(-b_ray, 0.0, t_top);  // the perigee, or the start for a rising ray
  vec3 depth = PieceDepth(h, r, b_ray, t_low, t_top, true);
  if (t_low > 0.0) depth += PieceDepth(h, r, b_ray, 0.0, t_low, false);
  depth += ozone_absorption.rgb * (OzoneDepth(h, r, b_ray, t_low, t_top) + OzoneDepth(h, r, b_ray, 0.0, t_low));
  frag_color = vec4(exp(-depth), 1.0);
}
