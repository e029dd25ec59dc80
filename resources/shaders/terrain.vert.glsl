// Terrain pass vertex stage: positions (km, relative to the scene origin, in float: the terrain
// spans at most 1000 km, so float keeps ~0.03 m there) made camera-relative and projected with the
// perspective camera of the SkyParams block. Depth comes from the fragment stage (gl_FragDepth).
layout(location = 0) in vec3 position_km;
layout(location = 1) in vec3 normal;

out vec3 from_camera_km;  // the vertex minus the camera (km)
out vec3 surface_normal;

// The near plane of the clip: 1 m. Clip z = w - 2 near is the infinite-far perspective, so only the
// near plane clips; the depth test uses the fragment's own log depth.
const float kNearKm = 1e-3;

void main() {
  vec3 relative = position_km - camera_position_km.xyz;
  from_camera_km = relative;
  surface_normal = normal;
  // A direction forward + x right' + y up' lands at ndc (x, y), right' and up' scaled by the field of view.
  float w = dot(relative, camera_forward.xyz);
  float x = dot(relative, camera_right.xyz) / dot(camera_right.xyz, camera_right.xyz);
  float y = dot(relative, camera_up.xyz) / dot(camera_up.xyz, camera_up.xyz);
  gl_Position = vec4(x, y, w - 2.0 * kNearKm, w);
}
