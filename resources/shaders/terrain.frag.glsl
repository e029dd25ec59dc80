// Terrain pass fragment stage: the lit terrain surface (SurfaceRadiance with the terrain's albedo)
// seen through the air in front of it — aerial perspective: surface x T(camera -> point) + the
// single scattering MarchView integrates from the camera up to the point. With AERIAL_PERSPECTIVE (the
// LUT method) the air in front comes from the froxel volume up to its depth, and from MarchView beyond it.
// Linear radiance out.
in vec3 from_camera_km;
in vec3 surface_normal;

out vec4 frag_color;

// Log depth over [kNearDepthKm, kFarDepthKm]: monotonic in the distance along each pixel's ray.
const float kNearDepthKm = 1e-3;
const float kFarDepthKm = 1e5;

void main() {
  float t = length(from_camera_km);
  vec3 d = from_camera_km / max(t, 1e-30);
#ifdef AERIAL_PERSPECTIVE
  ViewMarch march;
  if (t < lut_params.x) {
    // Froxel coordinates: the pixel's screen position (texel centres at the edges), slice from
    // t = D ((k + 1) / n)^2; in front of the first slice, blend from the camera (nothing in between).
    vec3 size = vec3(textureSize(aerial_inscatter, 0));
    vec2 unit = gl_FragCoord.xy / viewport.xy;
    float slice = sqrt(t / lut_params.x) * size.z - 1.0;
    float weight = clamp(slice + 1.0, 0.0, 1.0);
    vec3 uvw = vec3(TextureCoordFromUnitRange(unit.x, size.x), TextureCoordFromUnitRange(unit.y, size.y),
                    (max(slice, 0.0) + 0.5) / size.z);
    march.inscatter = weight * texture(aerial_inscatter, uvw).rgb;
    march.transmittance = mix(vec3(1.0), texture(aerial_transmittance, uvw).rgb, weight);
  } else {
    march = MarchView(d, t);
  }
#else
  ViewMarch march = MarchView(d, t);
#endif
  vec3 oc = camera_from_center_km.xyz;
  float r0 = camera_from_center_km.w;
  float b = dot(oc, d);
  float h = max(AltitudeAlong(planet.w, r0, b, t), 0.0);
  vec3 up = normalize(oc + from_camera_km);
  float b_sun = dot(oc, sun_direction.xyz) + t * dot(d, sun_direction.xyz);
  vec3 n = normalize(surface_normal);
  vec3 surface = SurfaceRadiance(terrain_albedo.rgb, h, planet.x + h, b_sun, n, up);
  vec3 radiance = march.inscatter * sun_irradiance.rgb + march.transmittance * surface;
  frag_color = SanitizedColor(radiance);
  float depth = log2(max(t, kNearDepthKm) / kNearDepthKm) / log2(kFarDepthKm / kNearDepthKm);
  gl_FragDepth = clamp(depth, 0.0, 1.0);
}
