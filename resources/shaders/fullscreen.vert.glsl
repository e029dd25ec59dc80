// Full-screen triangle made from gl_VertexID alone (draw 3 vertices, no vertex buffer): corners (-1,-1),
// (3,-1), (-1,3) in clip space cover the viewport, and uv runs from 0 to 1 across it.
out vec2 uv;

void main() {
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  uv = corner;
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
