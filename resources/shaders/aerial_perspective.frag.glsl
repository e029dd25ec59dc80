// Aerial-perspective pass (Hillaire 2020, section 5.4), first of its two draws: every froxel of the volume
// in one draw, its slices side by side in an atlas of lut_size.w slices a row, the in-scattered radiance
// and transmittance of the froxel's own piece of its ray alone, from the slice before's distance to its own
// (MarchBetween). The second draw (aerial_scan.frag.glsl) sums the pieces from the camera, so the ray to
// the last slice is marched once rather than once per slice (the sum of a march's pieces is the march: the
// piece's transmittance multiplies, its light is attenuated by the pieces in front). TERRAIN_SHAFTS: the
// terrain's shadow in the in-scattered light (light shafts), and in the third output the single scattering
// it took out (the sky pass subtracts the last slice's from the sky-view LUT's open-sky light); without it
// that output is 0.
layout(location = 0) out vec4 inscatter_out;
layout(location = 1) out vec4 transmittance_out;
layout(location = 2) out vec4 shaft_loss_out;

// View samples a piece: the scene's count spread over the slices, at least kAerialPieceSamples. Fewer
// blur the light shafts: built-in earth-sunset at 640 x 360, single scattering, against the raymarch at
// 256 x 32, p95 2.29 % with 2 a piece, 2.06 % with 3, 2.00 % with 4 (2.12 % when each froxel marched from
// the camera); the piece's cost is mostly its setup, so 4 cost what 2 did.
const int kAerialPieceSamples = 4;

void main() {
  // The atlas cell (slice) of this fragment and its texel in the slice.
  vec2 cell = floor(gl_FragCoord.xy / lut_size.xy);
  int lut_slice = int(cell.y * lut_size.w + cell.x);
  vec2 ndc = 2.0 * UnitRangeOfTexel(gl_FragCoord.xy - cell * lut_size.xy, lut_size.xy) - 1.0;
  vec3 d = normalize(camera_forward.xyz + ndc.x * camera_right.xyz + ndc.y * camera_up.xyz);
  int count = max(kAerialPieceSamples, int(ceil(float(samples.x) / lut_size.z)));
  float t0 = lut_slice == 0 ? 0.0 : AerialSliceDistance(float(lut_slice - 1), lut_size.z);
  // Not stopped at the sphere: terrain stands on and above it, and a froxel a little below the horizon
  // must not hold a ray cut short where its neighbour's terrain point is still in the air.
  ViewMarch march =
      MarchBetween(CameraOrigin(), d, t0, AerialSliceDistance(float(lut_slice), lut_size.z), count, false);
  inscatter_out = vec4(march.inscatter, 1.0);
  transmittance_out = vec4(march.transmittance, 1.0);
  shaft_loss_out = vec4(march.shaft_loss, 1.0);
}
