// Sky-view LUT pass (Hillaire 2020, section 5.3): per texel of lut_common.glsl's mapping, the in-scattered
// radiance along that direction from the camera (MarchView, render.view_samples segments, sun light
// through the transmittance LUT, plus the multiple-scattering term when MULTIPLE_SCATTERING).
out vec4 frag_color;

void main() {
  vec3 d = SkyViewDirection(MakeSkyViewFrame(), gl_FragCoord.xy, lut_size.xy);
  frag_color = vec4(MarchView(d, kNoLimit).inscatter, 1.0);
}
