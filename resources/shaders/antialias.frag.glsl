// Terrain silhouette anti-aliasing (docs/conventions.md, "Anti-aliased terrain silhouettes"): a
// morphological filter (after Reshetov 2009, "Morphological antialiasing", and Lottes 2009, FXAA, for the
// edge orientation and the search along the edge) on the HDR image, driven by the terrain's coverage mask
// (terrain_distance > 0) instead of luminance. Only pixels with a 4-neighbour on the other side of the
// silhouette are written; every other pixel is discarded, so the sky away from the terrain and the terrain's
// interior keep their values bit for bit. A silhouette pixel is mixed with its neighbour across the edge by
// the area that a reconstructed edge line gives the neighbour's side within it:
//   1. Orientation (FXAA): the edge runs along x when the mask varies more along y, else along y.
//   2. Search along the edge, both ways, up to kSearch pixels, for where the run of the edge ends: our side
//      flips (the edge steps toward our pixel: half a pixel into our row) or the far side flips (it steps
//      away: half a pixel into the neighbour's row).
//   3. The edge line (MLAA's shapes): through the steps' midpoints and height 0 at the run's centre (a Z or
//      a U); with one end found, the centre between it and the search's limit, flat beyond (an L: running
//      the line on to the limit instead smeared the pixels next to an isolated one-pixel bump over 16 pixels,
//      and measured worse against the supersampled renders, antialias_test.cpp); with none, a straight
//      edge: no change.
//   4. The neighbour's share of our pixel: the mean over 4 points across the pixel's width of the line's
//      depth into our pixel, in [0, 1/2].
// Mixing finite, non-negative radiances with a weight in [0, 1/2] keeps every pixel finite and >= 0 (the
// image's values are at most 1e30).
uniform sampler2D hdr_unfiltered;    // the HDR image before the filter (a copy)
uniform sampler2D terrain_distance;  // > 0 where the terrain covers the pixel

out vec4 frag_color;

const int kSearch = 16;

ivec2 image_max;

float Covered(ivec2 p) { return texelFetch(terrain_distance, clamp(p, ivec2(0), image_max), 0).r > 0.0 ? 1.0 : 0.0; }

// The signed height of the edge line at x (pixels along the edge from our pixel's centre) in units of
// pixels toward the neighbour: the line passes (x_left, h_left), (x_center, 0), (x_right, h_right).
float EdgeHeight(float x, float x_left, float h_left, float x_center, float x_right, float h_right) {
  if (x <= x_center) return h_left * (x_center - x) / max(x_center - x_left, 1e-6);
  return h_right * (x - x_center) / max(x_right - x_center, 1e-6);
}

void main() {
  image_max = textureSize(terrain_distance, 0) - 1;
  ivec2 p = ivec2(gl_FragCoord.xy);
  float m = Covered(p);
  float n = Covered(p + ivec2(0, 1));
  float s = Covered(p + ivec2(0, -1));
  float e = Covered(p + ivec2(1, 0));
  float w = Covered(p + ivec2(-1, 0));
  if (n == m && s == m && e == m && w == m) discard;
  float ne = Covered(p + ivec2(1, 1));
  float nw = Covered(p + ivec2(-1, 1));
  float se = Covered(p + ivec2(1, -1));
  float sw = Covered(p + ivec2(-1, -1));
  // 1. Orientation: "along x" when the mask's second difference across y dominates (FXAA's edgeHorz).
  float across_y = 2.0 * abs(n + s - 2.0 * m) + abs(ne + se - 2.0 * e) + abs(nw + sw - 2.0 * w);
  float across_x = 2.0 * abs(e + w - 2.0 * m) + abs(ne + nw - 2.0 * n) + abs(se + sw - 2.0 * s);
  bool y_differs = n != m || s != m;
  bool x_differs = e != m || w != m;
  bool along_x = y_differs && (across_y >= across_x || !x_differs);
  ivec2 across = along_x ? (n != m ? ivec2(0, 1) : ivec2(0, -1)) : (e != m ? ivec2(1, 0) : ivec2(-1, 0));
  ivec2 along = along_x ? ivec2(1, 0) : ivec2(0, 1);
  // 2. The run's ends: distance in pixels (kSearch + 1: not found) and the step's height there.
  float end_distance[2];
  float end_height[2];
  for (int side = 0; side < 2; ++side) {
    ivec2 step = side == 0 ? along : -along;
    end_distance[side] = float(kSearch + 1);
    end_height[side] = 0.0;
    ivec2 q = p;
    for (int k = 1; k <= kSearch; ++k) {
      q += step;
      if (any(lessThan(q, ivec2(0))) || any(greaterThan(q, image_max))) break;  // the image's border
      if (Covered(q) != m) {  // our side flips: the edge steps into our row
        end_distance[side] = float(k);
        end_height[side] = -0.5;
        break;
      }
      if (Covered(q + across) == m) {  // the far side flips: the edge steps into the neighbour's row
        end_distance[side] = float(k);
        end_height[side] = 0.5;
        break;
      }
    }
  }
  bool found_right = end_height[0] != 0.0;
  bool found_left = end_height[1] != 0.0;
  if (!found_right && !found_left) discard;  // a straight edge: the pixel is wholly on its side
  // 3. The line: the run's boundaries at x_right = d+ - 1/2, x_left = -(d- - 1/2) (an end not found: at the
  // search's limit, height 0).
  float x_right = end_distance[0] - 0.5;
  float x_left = -(end_distance[1] - 0.5);
  float x_center = 0.5 * (x_left + x_right);
  // 4. The neighbour's share: the line's depth into our pixel (negative heights), at 4 points across it.
  float share = 0.0;
  for (int i = 0; i < 4; ++i) {
    float x = (float(i) + 0.5) / 4.0 - 0.5;
    share += clamp(-EdgeHeight(x, x_left, end_height[1], x_center, x_right, end_height[0]), 0.0, 1.0);
  }
  share *= 0.25;
  if (share <= 0.0) discard;
  vec4 own = texelFetch(hdr_unfiltered, p, 0);
  vec4 neighbour = texelFetch(hdr_unfiltered, clamp(p + across, ivec2(0), image_max), 0);
  frag_color = vec4(mix(own.rgb, neighbour.rgb, share), 1.0);
}
