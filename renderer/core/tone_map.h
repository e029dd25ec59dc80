// The display transform, in double: the CPU twin of the tone-map pass (resources/shaders/tonemap.frag.glsl),
// which tests hold the pass's 8-bit image to. Linear radiance x 2^exposure_ev (non-finite values and
// negatives -> 0), then the tone curve, then the sRGB transfer function (IEC 61966-2-1); the pass adds a
// dither of at most +-0.5/255 before the 8-bit target rounds.
#pragma once

#include "renderer/core/scene.h"

namespace sky::core {

// Narkowicz 2015, "ACES Filmic Tone Mapping Curve" (a fit of the ACES RRT + ODT), clamped to [0, 1].
double AcesCurve(double x);

// The sRGB encoding of a linear value in [0, 1] (clamped), exact: 12.92 c up to 0.0031308, else
// 1.055 c^(1/2.4) - 0.055.
double EncodeSrgb(double linear);

// The display value in [0, 1] of each channel of `radiance` at `exposure_ev` under `tonemap`.
Rgb DisplayValue(const Rgb& radiance, double exposure_ev, Tonemap tonemap);

}  // namespace sky::core
