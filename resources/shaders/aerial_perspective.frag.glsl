// Aerial-perspective pass (Hillaire 2020, section 5.4): every froxel of the volume in one draw, its slices
// side by side in an atlas of lut_size.w slices a row (copied into the two 3D textures after the draw),
// in-scattered radiance and transmittance from the camera to the froxel's distance along its direction
// (MarchView cut short there). TERRAIN_SHAFTS: the terrain's shadow in the in-scattered light (light
// shafts), and in the third output the single scattering it took out (the sky pass subtracts the last
// slice's from the sky-view LUT's open-sky light); without it that output is 0.
layout(location = 0) out vec4 inscatter_out;
layout(location = 1) out vec4 transmittance_out;
layout(location = 2) out vec4 shaft_loss_out;

void main() {
  // The atlas cell (slice) of this fragment and its texel in the slice.
  vec2 cell = floor(gl_FragCoord.xy / lut_size.xy);
  int lut_slice = int(cell.y * lut_size.w + cell.x);
  vec2 ndc = 2.0 * UnitRangeOfTexel(gl_FragCoord.xy - cell * lut_size.xy, lut_size.xy) - 1.0;
  vec3 d = normalize(camera_forward.xyz + ndc.x * camera_right.xyz + ndc.y * camera_up.xyz);
  // The view samples in proportion to the slice's index, at least 4 (Hillaire 2020's volume marches each
  // froxel from the camera: a near slice's short ray needs few; the last slice gets the scene's count).
  int count = max(4, int(ceil(float(samples.x) * float(lut_slice + 1) / float(lut_size.z))));
  // Not stopped at the sphere: terrain stands on and above it, and a froxel a little below the horizon
  // must not hold a ray cut short where its neighbour's terrain point is still in the air.
  ViewMarch march = MarchViewSamples(d, AerialSliceDistance(float(lut_slice), lut_size.z), count, false);
  inscatter_out = vec4(march.inscatter, 1.0);
  transmittance_out = vec4(march.transmittance, 1.0);
  shaft_loss_out = vec4(march.shaft_loss, 1.0);
}
