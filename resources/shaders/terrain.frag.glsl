// Terrain pass fragment stage: the nearest surface's distance from the camera along the pixel's ray (km)
// and its unit normal (interpolated), nothing lit: the aerial-perspective composite lights each covered
// pixel once (aerial_composite.frag.glsl), so a small triangle's partly covered 4 x 4 blocks, which a
// software rasterizer shades whole, cost only this. LOG_DEPTH (no clip control): the depth test runs on
// log2(t / near) / log2(far / near), written here (kNearDepthKm, kFarDepthKm: the shared constants chunk,
// renderer/sky_params.h).
in vec3 from_camera_km;
in vec3 surface_normal;

layout(location = 0) out vec4 surface_out;  // r: distance (km); gba: unit normal

void main() {
  float t = length(from_camera_km);
  surface_out = vec4(t, normalize(surface_normal));
#ifdef LOG_DEPTH
  float depth = log2(max(t, kNearDepthKm) / kNearDepthKm) / log2(kFarDepthKm / kNearDepthKm);
  gl_FragDepth = clamp(depth, 0.0, 1.0);
#endif
}
