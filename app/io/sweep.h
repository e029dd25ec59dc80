// Sequences: a sweep of one numeric preset field (or the time of day) over evenly spaced values, and
// the printf-style frame names they are written to (`skyeditor render --sweep`, File > Render
// sequence). Pure: no GL, no files.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "presets/preset.h"
#include "renderer/core/sun_arc.h"

namespace sky::app {

// The time of day's pointer (renderer/core/sun_arc.h): a sweep of it moves the sun along its arc.
inline constexpr std::string_view kTimeOfDayPointer = core::kTimeOfDayPointer;
// The most frames one sweep renders.
inline constexpr int kMaxSweepCount = 100000;

struct Sweep {
  std::string pointer;  // a number or integer field, one channel of an RGB or vector ("/sun/irradiance/0"),
                        // or kTimeOfDayPointer
  double from = 0.0;
  double to = 0.0;
  int count = 0;         // values from `from` to `to`, ends included; 1: only `from`
  bool integer = false;  // an integer field: values are rounded to the nearest integer
};

struct SweepParse {
  std::optional<Sweep> sweep;
  std::string error;  // names the part that is wrong: the pointer, FROM, TO or COUNT
};

// Parses "POINTER=FROM:TO:COUNT". FROM and TO must lie in the field's range (docs/presets.md), COUNT
// is a whole number from 1 to kMaxSweepCount.
SweepParse ParseSweep(std::string_view text);

// The index-th of the sweep's values (index in [0, count)): from + (to - from) * index / (count - 1).
double SweepValue(const Sweep& sweep, int index);

// The preset with the sweep's field set to `value`, validated like a file (presets/overrides.h); the
// time of day moves the sun along its arc.
presets::LoadResult ApplySweepValue(const presets::Preset& preset, const Sweep& sweep, double value);

// Checks a frame-name pattern: exactly one integer conversion (%d, %5d or %05d, width at most 9), any
// other '%' doubled as "%%". Returns the error, empty when it is fine.
std::string CheckFramePattern(std::string_view pattern);
// The pattern with its conversion replaced by `index` (CheckFramePattern must accept it).
std::string FrameFileName(std::string_view pattern, int index);

}  // namespace sky::app
