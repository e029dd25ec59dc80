// Transmittance LUT pass: per texel (h, mu) of Bruneton's parameterization (lut_common.glsl), the
// transmittance along the ray to the top of the atmosphere, exp(-optical depth), summed over segments.
out vec4 frag_color;

// Midpoint segments per piece of the ray: one piece from the lowest point upward, and for a ray that
// descends first one more from the start down to its lowest point (perigee), each with boundaries dense
// near the lowest point, where the air is densest. 32: the optical depth within 5e-5 (median) and 2.3e-3
// (max) of the CPU reference's (tests/renderer/lut_test.cpp, TransmittanceLutMatchesTheReference); 64 halved
// that at twice the cost (10 ms of a cold frame on llvmpipe), 16 showed in the sky's error at 128 view
// samples (median 0.076 -> 0.091 %).
const int kStepsPerPiece = 32;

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
    depth += Extinction(MeanDensities(h_previous, h_mid, h_next)) * abs(next - previous);
    previous = next;
    h_previous = h_next;
  }
  return depth;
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
  frag_color = vec4(exp(-depth), 1.0);
}
