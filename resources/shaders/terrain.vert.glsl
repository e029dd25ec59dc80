// Terrain pass vertex stage: positions (km, relative to the camera: the level-of-detail mesh is rebuilt
// for each camera position in double and uploaded camera-relative, so float is exact where it matters,
// renderer/terrain_mesh_buffers.h) projected with the perspective camera of the SkyParams block, with an
// infinite far plane and the near plane at 1 m.
// REVERSED_Z (glClipControl with a [0, 1] depth range, a float depth buffer cleared to 0, test GREATER):
// depth = near / w, relative precision constant with distance, and the early depth test stays on. Without
// it (GL 3.3 drivers lacking ARB_clip_control) the fragment stage writes a log depth (LOG_DEPTH).
layout(location = 0) in vec3 position_km;  // minus the camera
layout(location = 1) in vec3 normal;

out vec3 from_camera_km;  // the vertex minus the camera (km)
out vec3 surface_normal;

void main() {
  vec3 relative = position_km;
  from_camera_km = relative;
  surface_normal = normal;
  // A direction forward + x right' + y up' lands at ndc (x, y), right' and up' scaled by the field of view.
  float w = dot(relative, camera_forward.xyz);
  float x = dot(relative, camera_right.xyz) / dot(camera_right.xyz, camera_right.xyz);
  float y = dot(relative, camera_up.xyz) / dot(camera_up.xyz, camera_up.xyz);
#ifdef REVERSED_Z
  // Clip volume 0 <= z <= w: z = near clips at w = near and nowhere beyond; ndc z = near / w.
  gl_Position = vec4(x, y, kNearDepthKm, w);
#else
  // ndc z = 1 - 2 near / w in [-1, 1) for w >= near: only the near plane clips; the depth written is
  // the fragment's log depth.
  gl_Position = vec4(x, y, w - 2.0 * kNearDepthKm, w);
#endif
}
