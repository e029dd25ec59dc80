// Terrain pass fragment stage: the lit terrain surface alone (SurfaceRadiance with the terrain's albedo,
// TerrainAlbedo of terrain_albedo.glsl at the fragment's altitude and interpolated normal; with
// TERRAIN_SHADOW the sun through the terrain's shadow map, terrain_shadow.glsl; linear radiance) and its distance from the camera along the pixel's ray (km). The air in front of it is added
// once per pixel by the aerial-perspective composite (aerial_composite.frag.glsl), so overdrawn fragments
// cost only this shading. LOG_DEPTH (no clip control): the depth test runs on
// log2(t / near) / log2(far / near), written here (kNearDepthKm, kFarDepthKm: the shared constants chunk,
// renderer/sky_params.h).
in vec3 from_camera_km;
in vec3 surface_normal;

layout(location = 0) out vec4 surface_out;
layout(location = 1) out float distance_out;

void main() {
  float t = length(from_camera_km);
  vec3 d = from_camera_km / max(t, 1e-30);
  vec3 oc = camera_from_center_km.xyz;
  float r0 = camera_from_center_km.w;
  float b = dot(oc, d);
  float h = max(AltitudeAlong(planet.w, r0, b, t), 0.0);
  vec3 up = normalize(oc + from_camera_km);
  float b_sun = dot(oc, sun_direction.xyz) + t * dot(d, sun_direction.xyz);
  vec3 n = normalize(surface_normal);
  vec3 albedo = TerrainAlbedo(ground_albedo.rgb, h, dot(n, up));
#ifdef TERRAIN_SHADOW
  // The terrain's own shadow from the sun's shadow map, the point lifted along its normal.
  float sun_visible = TerrainSunVisibility(from_camera_km, n);
#else
  float sun_visible = 1.0;
#endif
  surface_out = SanitizedColor(SurfaceRadianceShadowed(albedo, h, planet.x + h, b_sun, n, up, sun_visible));
  distance_out = t;
#ifdef LOG_DEPTH
  float depth = log2(max(t, kNearDepthKm) / kNearDepthKm) / log2(kFarDepthKm / kNearDepthKm);
  gl_FragDepth = clamp(depth, 0.0, 1.0);
#endif
}
