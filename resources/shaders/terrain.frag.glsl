// Terrain pass fragment stage: the nearest surface's distance from the camera along the pixel's ray (km,
// its own R32F target, cleared to 0) and its unit normal (interpolated; RGBA32F, not cleared), nothing lit: the aerial-perspective composite lights each covered
// pixel once (aerial_composite.frag.glsl), so a small triangle's partly covered 4 x 4 blocks, which a
// software rasterizer shades whole, cost only this. LOG_DEPTH (no clip control): the depth test runs on
// log2(t / near) / log2(far / near), written here (kNearDepthKm, kFarDepthKm: the shared constants chunk,
// renderer/sky_params.h).
in vec3 from_camera_km;
in vec3 surface_normal;

layout(location = 0) out float distance_out;  // km
layout(location = 1) out vec4 normal_out;     // rgb: unit normal

void main() {
  float t = length(from_camera_km);
  distance_out = t;
  normal_out = vec4(normalize(surface_normal), 0.0);
#ifdef LOG_DEPTH
  float depth = log2(max(t, kNearDepthKm) / kNearDepthKm) / log2(kFarDepthKm / kNearDepthKm);
  gl_FragDepth = clamp(depth, 0.0, 1.0);
#endif
}
