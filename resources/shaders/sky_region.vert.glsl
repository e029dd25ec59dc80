// Sky pass vertex stage for its regions (renderer/core/sky_regions.h): a vertex is a unit direction from
// the camera, projected with the perspective camera of the SkyParams block as terrain.vert.glsl projects a
// point; clipping at w = 0 keeps exactly the rays in front of the camera, so a triangle covers the pixels
// whose view rays lie in its spherical triangle. The fragment stage computes its ray from gl_FragCoord
// (ViewDirection), as over the full-screen triangle; no depth is tested.
layout(location = 0) in vec3 direction;

void main() {
  float w = dot(direction, camera_forward.xyz);
  float x = dot(direction, camera_right.xyz) / dot(camera_right.xyz, camera_right.xyz);
  float y = dot(direction, camera_up.xyz) / dot(camera_up.xyz, camera_up.xyz);
  gl_Position = vec4(x, y, 0.0, w);
}
