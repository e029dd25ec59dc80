// Tone-map pass: HDR linear radiance x 2^exposure -> filmic (ACES fit), Reinhard or clamp -> sRGB,
// with a triangular dither of +-0.5/255 before the 8-bit target quantizes it. FALSE_COLOUR (the editor's
// clipping view) shows instead red where the display clips (a channel at 255), blue where the exposed
// luminance is more than FALSE_COLOUR_DARK_STOPS stops below middle grey, and the display's luminance in
// grey elsewhere, undithered (renderer/sky_renderer.h, ViewMode).
uniform sampler2D hdr_image;
uniform float exposure_scale;  // 2^exposure_ev (unitless)

out vec4 frag_color;

// Narkowicz 2015, "ACES Filmic Tone Mapping Curve": a fit of the ACES RRT + ODT.
vec3 Aces(vec3 x) { return clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0); }

// The sRGB transfer function (IEC 61966-2-1): 12.92 c up to 0.0031308, else 1.055 c^(1/2.4) - 0.055, the
// power replaced by a minimax fit over [0.0031308, 1] in c^(1/2), c^(1/4), c^(1/8) and c (three square
// roots, which llvmpipe runs natively, where pow is a log2 and an exp2 polynomial: the pass 4.6-5.0 -> 4.0-4.1
// ms at 1280 x 720). Largest error 3.2e-5, 1/120 of an 8-bit step (the dither is half a step); the CPU twin,
// renderer/core/tone_map.h, is exact, and tests/renderer/sky_renderer_test.cpp holds this pass to it.
vec3 EncodeSrgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  vec3 s1 = sqrt(c);
  vec3 s2 = sqrt(s1);
  vec3 s3 = sqrt(s2);
  vec3 curve = 0.65396138 * s1 + 0.68878054 * s2 - 0.31853649 * s3 - 0.02018569 * c - 0.00405125;
  return mix(curve, 12.92 * c, lessThanEqual(c, vec3(0.0031308)));
}

// A uniform value in [0, 1) from integer pixel coordinates (integer hash, after Jarzynski and Olano 2020, PCG).
float Hash(uvec2 p, uint salt) {
  uint v = p.x * 1664525u + p.y * 22695477u + salt * 2891336453u;
  v = v * 747796405u + 2891336453u;
  uint word = ((v >> ((v >> 28u) + 4u)) ^ v) * 277803737u;
  word = (word >> 22u) ^ word;
  return float(word >> 8u) * (1.0 / 16777216.0);
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec3 hdr = texelFetch(hdr_image, pixel, 0).rgb * exposure_scale;
  hdr = mix(hdr, vec3(0.0), not(lessThan(abs(hdr), vec3(3.0e38))));  // NaN or Inf -> 0
  hdr = max(hdr, vec3(0.0));
#if defined(TONEMAP_ACES)
  vec3 mapped = Aces(hdr);
#elif defined(TONEMAP_REINHARD)
  vec3 mapped = hdr / (1.0 + hdr);
#else
  vec3 mapped = clamp(hdr, 0.0, 1.0);
#endif
  vec3 srgb = EncodeSrgb(mapped);
#if defined(FALSE_COLOUR)
  float exposed = dot(hdr, vec3(0.2126, 0.7152, 0.0722));  // ITU-R BT.709 luminance
  vec3 grey = EncodeSrgb(vec3(dot(mapped, vec3(0.2126, 0.7152, 0.0722))));
  if (any(greaterThanEqual(srgb, vec3(254.5 / 255.0)))) {
    frag_color = vec4(1.0, 0.0, 0.0, 1.0);
  } else if (exposed < FALSE_COLOUR_MIDDLE_GREY * exp2(-FALSE_COLOUR_DARK_STOPS)) {
    frag_color = vec4(0.0, 0.0, 1.0, 1.0);
  } else {
    frag_color = vec4(grey, 1.0);
  }
  return;
#endif
  float dither = (Hash(uvec2(pixel), 1u) + Hash(uvec2(pixel), 2u) - 1.0) * (0.5 / 255.0);
  frag_color = vec4(clamp(srgb + dither, 0.0, 1.0), 1.0);
}
