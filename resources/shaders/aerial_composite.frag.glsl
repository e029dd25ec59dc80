// Aerial-perspective composite: full-screen draws over the terrain's pixels that light the surface and add
// the air between the camera and it, radiance = inscatter x E + transmittance x surface. The surface point
// comes from the terrain pass's targets (distance along the pixel's ray, normal), lit as the ground is
// (SurfaceRadianceShadowed with TerrainAlbedo of terrain_albedo.glsl at its altitude and slope; with
// TERRAIN_SHADOW the sun through the terrain's shadow map, terrain_shadow.glsl, the point lifted along its
// normal). The raymarch marches every pixel (MarchView). The LUT method splits the pixels by stencil,
// because a software rasterizer (llvmpipe) runs both sides of a branch that diverges within its block of
// pixels, so one program holding the volume lookup and the march costs the march's code on every pixel:
// the renderer marks the pixels beyond the volume's depth (the volume's sphere drawn with the depth test),
// AERIAL_PERSPECTIVE reads the froxel volume on the others, and the program without it marches the marked
// ones (renderer/sky_renderer.cpp).
uniform sampler2D terrain_distance;  // r: km from the camera to the surface along the pixel's ray
uniform sampler2D terrain_normal;    // rgb: the surface's unit normal

out vec4 frag_color;

// The lit surface t km along unit direction d from the camera, unit normal n (linear radiance).
vec3 TerrainSurfaceRadiance(vec3 d, float t, vec3 n) {
  vec3 oc = camera_from_center_km.xyz;
  float r0 = camera_from_center_km.w;
  float h = max(AltitudeAlong(planet.w, r0, dot(oc, d), t), 0.0);
  vec3 up = normalize(oc + t * d);
  float b_sun = dot(oc, sun_direction.xyz) + t * dot(d, sun_direction.xyz);
  vec3 albedo = TerrainAlbedo(ground_albedo.rgb, h, dot(n, up));
#ifdef TERRAIN_SHADOW
  float sun_visible = TerrainSunVisibility(t * d, n);
#else
  float sun_visible = 1.0;
#endif
  return SanitizedColor(SurfaceRadianceShadowed(albedo, h, planet.x + h, b_sun, n, up, sun_visible)).rgb;
}

void main() {
  float t = texelFetch(terrain_distance, ivec2(gl_FragCoord.xy), 0).r;
  vec3 n = texelFetch(terrain_normal, ivec2(gl_FragCoord.xy), 0).rgb;
  vec3 d = ViewDirection(gl_FragCoord.xy);
#ifdef AERIAL_PERSPECTIVE
  // Only pixels nearer than the volume's depth (t < lut_params.x) reach this variant. Froxel coordinates:
  // the pixel's screen position (texel centres at the edges), slice from t = D ((k + 1) / n)^2; in front
  // of the first slice, blend from the camera (nothing in between).
  ViewMarch march;
  vec3 size = vec3(textureSize(aerial_inscatter, 0));
  vec2 unit = gl_FragCoord.xy / viewport.xy;
  float slice = sqrt(t / lut_params.x) * size.z - 1.0;
  float weight = clamp(slice + 1.0, 0.0, 1.0);
  vec3 uvw = vec3(TextureCoordFromUnitRange(unit.x, size.x), TextureCoordFromUnitRange(unit.y, size.y),
                  (max(slice, 0.0) + 0.5) / size.z);
  march.inscatter = weight * texture(aerial_inscatter, uvw).rgb;
  march.transmittance = mix(vec3(1.0), texture(aerial_transmittance, uvw).rgb, weight);
#else
  ViewMarch march = MarchView(d, t);
#endif
  vec3 inscatter = SanitizedColor(march.inscatter * sun_irradiance.rgb).rgb;
  frag_color = SanitizedColor(inscatter + clamp(march.transmittance, 0.0, 1.0) * TerrainSurfaceRadiance(d, t, n));
}
