// Aerial-perspective pass, second draw: each froxel's in-scattered radiance, transmittance and shaft loss
// from the camera, the pieces of the slices up to its own (aerial_perspective.frag.glsl's atlas) summed front
// to back: light += T x piece light, T *= piece transmittance. Written into an atlas of the same layout,
// then copied into the volume's 3D textures (renderer/sky_renderer.cpp, DrawLutPass).
uniform sampler2D aerial_piece_inscatter;
uniform sampler2D aerial_piece_transmittance;
uniform sampler2D aerial_piece_shaft_loss;

layout(location = 0) out vec4 inscatter_out;
layout(location = 1) out vec4 transmittance_out;
layout(location = 2) out vec4 shaft_loss_out;

void main() {
  ivec2 size = ivec2(lut_size.xy);
  int row = int(lut_size.w);
  ivec2 cell = ivec2(gl_FragCoord.xy) / size;
  ivec2 texel = ivec2(gl_FragCoord.xy) - cell * size;
  int lut_slice = cell.y * row + cell.x;
  vec3 inscatter = vec3(0.0);
  vec3 transmittance = vec3(1.0);
  vec3 shaft_loss = vec3(0.0);
  for (int k = 0; k <= lut_slice; ++k) {
    ivec2 at = ivec2(k % row, k / row) * size + texel;
    inscatter += transmittance * texelFetch(aerial_piece_inscatter, at, 0).rgb;
    shaft_loss += transmittance * texelFetch(aerial_piece_shaft_loss, at, 0).rgb;
    transmittance *= texelFetch(aerial_piece_transmittance, at, 0).rgb;
  }
  inscatter_out = vec4(inscatter, 1.0);
  transmittance_out = vec4(transmittance, 1.0);
  shaft_loss_out = vec4(shaft_loss, 1.0);
}
