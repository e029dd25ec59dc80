// Terrain shadow pass vertex stage: the terrain's camera-relative vertices into cascade `shadow_cascade`'s
// map, an orthographic projection along the sun (terrain_shadow.glsl's ShadowCoord). Depth clamping is on,
// so casters nearer the sun than the map's depth range land on its near plane and still cast.
layout(location = 0) in vec3 position_km;  // minus the camera

uniform int shadow_cascade;

void main() {
  vec3 coord = ShadowCoord(shadow_cascade, position_km);
  gl_Position = vec4(2.0 * coord - 1.0, 1.0);
}
