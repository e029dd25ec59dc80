// The sky pass's ground mask (SkyRenderer::Render, "the ground the terrain leaves"): drawn over the ground
// region's triangles with colour writes off, it keeps only the pixels whose ray hits the planet's sphere, by
// the sky pass's own ground test (sky_lut.frag.glsl's, MarchView's), so that the ground's march runs on
// those pixels alone; the rest of the region (its margin above the horizon) falls to the open sky's
// program. The stencil marks the survivors.
void main() {
  vec3 d = ViewDirection(gl_FragCoord.xy);
  float b = dot(camera_from_center_km.xyz, d);
  float g0;
  float g1;
  if (!(b < 0.0 && SolveSphere(b, planet.w * (camera_from_center_km.w + planet.x), g0, g1))) discard;
}
