// Terrain shadows (docs/conventions.md, "Terrain shadows"): the sun's depth map of the terrain in four
// cascades around the camera (fitted by renderer/core/terrain_shadow.h, the ShadowParams block mirrored by
// sky::render::ShadowParams in renderer/sky_params.h), read through a comparison sampler with bilinear
// filtering. Positions are relative to the camera (km), as the terrain's vertices are. Follows
// atmosphere_common.glsl (and lut_common.glsl) in the programs with TERRAIN_SHADOW or TERRAIN_SHAFTS.
layout(std140) uniform ShadowParams {
  vec4 shadow_u[4];     // per cascade: xyz the light's u axis / (2 half side) (1/km); w: 0.5 - centre_u / (2 half
                        // side), the centre relative to the camera (the map follows the camera exactly)
  vec4 shadow_v[4];     // per cascade: the same for the v axis
  vec4 shadow_depth[4]; // per cascade: xyz -sun / (2 depth range) (1/km); w: 0.5 (depth 0 toward the sun) plus
                        // the camera's travel along -sun since the map was drawn, / (2 depth range)
  vec4 shadow_radius;   // per cascade: receivers nearer the camera than this (km) read it
  vec4 shadow_texel;    // per cascade: a texel's side (km)
  vec4 shadow_options;  // x: cascades in use (0: every point lit); y: the blend fraction at a cascade's end;
                        // z: the hills' highest altitude (km): nothing above it is in a terrain shadow
};
uniform sampler2DArrayShadow terrain_shadow_map;

// The hills' highest altitude (km): no terrain shadow above it.
float TerrainShadowTopKm() { return shadow_options.z; }

// Where q falls in cascade c's map: texture x, y and the depth toward the sun.
vec3 ShadowCoord(int c, vec3 q) {
  return vec3(dot(q, shadow_u[c].xyz) + shadow_u[c].w, dot(q, shadow_v[c].xyz) + shadow_v[c].w,
              dot(q, shadow_depth[c].xyz) + shadow_depth[c].w);
}

// The fraction of cascade c's comparisons around q that find it lit: one bilinearly filtered tap (2 x 2
// texels of percentage-closer filtering).
float CascadeVisibility(int c, vec3 q) {
  vec3 coord = ShadowCoord(c, q);
  return texture(terrain_shadow_map, vec4(coord.xy, float(c), coord.z));
}

// The sun's visibility through the terrain at q (camera-relative km), 0 to 1: the nearest cascade that
// holds q's distance, blended into the next over the last shadow_options.y of its radius (the last fades to
// lit, as beyond the reach nothing is shadowed by the terrain). A surface passes its unit normal n, along
// which the point is lifted by 1.5 texels of each cascade (normal offset: no acne on lit slopes); a point
// in the air passes vec3(0).
float TerrainSunVisibility(vec3 q, vec3 n) {
  int count = int(shadow_options.x);
  float d = length(q);
  int c = 0;
  while (c < count && d >= shadow_radius[c]) ++c;
  if (c >= count) return 1.0;
  float visibility = CascadeVisibility(c, q + n * (1.5 * shadow_texel[c]));
  float blend_start = shadow_radius[c] * (1.0 - shadow_options.y);
  if (d > blend_start) {
    float next = c + 1 < count ? CascadeVisibility(c + 1, q + n * (1.5 * shadow_texel[c + 1])) : 1.0;
    visibility = mix(visibility, next, (d - blend_start) / (shadow_radius[c] - blend_start));
  }
  return visibility;
}
