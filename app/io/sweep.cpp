// Sweeps and frame-name patterns (app/io/sweep.h).
#include "app/io/sweep.h"

#include <charconv>
#include <cmath>
#include <vector>

#include "presets/overrides.h"
#include "renderer/core/scene_fields.h"
#include "renderer/core/sun_arc.h"

namespace sky::app {
namespace {

// "\"text\"", appended piece by piece: "\"" + std::string trips GCC 12's -Wrestrict at -O3.
std::string Quote(std::string_view text) {
  std::string quoted = "\"";
  quoted += text;
  quoted += '"';
  return quoted;
}

std::optional<double> FiniteNumber(std::string_view text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

struct Target {
  double min;
  double max;
  bool integer;
};

// The range of a sweepable pointer, or nullopt when it is not one.
std::optional<Target> SweepTarget(const std::string& pointer, std::string* why) {
  if (pointer == kTimeOfDayPointer) return Target{0.0, 24.0, false};
  if (const core::FieldDescriptor* field = core::FindField(pointer)) {
    if (field->type == core::FieldType::kNumber) return Target{field->min, field->max, false};
    if (field->type == core::FieldType::kInteger) return Target{field->min, field->max, true};
    if (field->type == core::FieldType::kRgb || field->type == core::FieldType::kVector3) {
      *why = "is three numbers; sweep one of them (" + pointer + "/0, /1 or /2)";
    } else {
      *why = "is not a number";
    }
    return std::nullopt;
  }
  const std::size_t slash = pointer.rfind('/');
  if (slash != std::string::npos && slash > 0) {
    const std::string index = pointer.substr(slash + 1);
    const core::FieldDescriptor* field = core::FindField(pointer.substr(0, slash));
    if (field != nullptr &&
        (field->type == core::FieldType::kRgb || field->type == core::FieldType::kVector3) &&
        (index == "0" || index == "1" || index == "2")) {
      return Target{field->min, field->max, false};
    }
  }
  *why = "is not a numeric preset field (docs/presets.md) or " + std::string(kTimeOfDayPointer);
  return std::nullopt;
}

}  // namespace

SweepParse ParseSweep(std::string_view text) {
  const std::string quoted = Quote(text);
  const std::size_t equals = text.find('=');
  if (equals == std::string_view::npos || text.empty() || text[0] != '/') {
    return {std::nullopt, quoted + ": expected POINTER=FROM:TO:COUNT, e.g. /sun/elevation_deg=-6:60:67"};
  }
  Sweep sweep;
  sweep.pointer = std::string(text.substr(0, equals));
  std::string why;
  const std::optional<Target> target = SweepTarget(sweep.pointer, &why);
  if (!target) return {std::nullopt, sweep.pointer + ": " + why};
  std::vector<std::string_view> parts;
  std::string_view rest = text.substr(equals + 1);
  for (std::size_t colon; (colon = rest.find(':')) != std::string_view::npos;) {
    parts.push_back(rest.substr(0, colon));
    rest = rest.substr(colon + 1);
  }
  parts.push_back(rest);
  if (parts.size() != 3) {
    return {std::nullopt, quoted + ": expected FROM:TO:COUNT after " + sweep.pointer + "=, got " +
                              std::to_string(parts.size()) + " part" + (parts.size() == 1 ? "" : "s")};
  }
  const std::string range =
      "[" + core::FormatNumber(target->min) + ", " + core::FormatNumber(target->max) + "]";
  const char* names[] = {"FROM", "TO"};
  double* values[] = {&sweep.from, &sweep.to};
  for (int i = 0; i < 2; ++i) {
    const std::optional<double> value = FiniteNumber(parts[static_cast<std::size_t>(i)]);
    if (!value) {
      return {std::nullopt, sweep.pointer + ": " + names[i] + " must be a number, got " +
                                Quote(parts[static_cast<std::size_t>(i)])};
    }
    if (*value < target->min || *value > target->max) {
      return {std::nullopt, sweep.pointer + ": " + names[i] + " " + core::FormatNumber(*value) +
                                " is outside the field's range " + range};
    }
    *values[i] = *value;
  }
  const std::string_view count = parts[2];
  int parsed = 0;
  const auto [end, error] = std::from_chars(count.data(), count.data() + count.size(), parsed);
  if (count.empty() || count.find_first_not_of("0123456789") != std::string_view::npos ||
      error != std::errc() || end != count.data() + count.size() || parsed < 1 || parsed > kMaxSweepCount) {
    return {std::nullopt, sweep.pointer + ": COUNT must be a whole number from 1 to " +
                              std::to_string(kMaxSweepCount) + ", got " + Quote(count)};
  }
  sweep.count = parsed;
  sweep.integer = target->integer;
  return {sweep, {}};
}

double SweepValue(const Sweep& sweep, int index) {
  if (sweep.count <= 1) return sweep.integer ? std::round(sweep.from) : sweep.from;
  // The last value is `to` exactly, not from + (to - from) * 1 rounded.
  const double t = static_cast<double>(index) / static_cast<double>(sweep.count - 1);
  const double value = index == sweep.count - 1 ? sweep.to : sweep.from + (sweep.to - sweep.from) * t;
  return sweep.integer ? std::round(value) : value;
}

presets::LoadResult ApplySweepValue(const presets::Preset& preset, const Sweep& sweep, double value) {
  if (sweep.pointer == kTimeOfDayPointer) {
    presets::LoadResult result;
    result.preset = preset;
    core::SetTimeOfDay(result.preset->scene.sun, value);
    return result;
  }
  const presets::Override override_value{sweep.pointer, core::FormatNumber(value)};
  return presets::ApplyOverrides(preset, std::span(&override_value, 1));
}

std::string CheckFramePattern(std::string_view pattern) {
  const std::string quoted = Quote(pattern);
  int conversions = 0;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') continue;
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < pattern.size() && pattern[j] >= '0' && pattern[j] <= '9') ++j;
    if (j >= pattern.size() || pattern[j] != 'd' || j - (i + 1) > 2 ||
        (j - (i + 1) == 2 && pattern[i + 1] != '0')) {
      return quoted + ": the frame index must be %d, %Nd or %0Nd (N at most 9); write a literal % as %%";
    }
    ++conversions;
    i = j;
  }
  if (conversions != 1) {
    return quoted + ": a sequence needs exactly one frame index (%d, %04d ...) in the output name, found " +
           std::to_string(conversions);
  }
  return {};
}

std::string FrameFileName(std::string_view pattern, int index) {
  std::string name;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') {
      name.push_back(pattern[i]);
      continue;
    }
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      name.push_back('%');
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    const bool zeros = j < pattern.size() && pattern[j] == '0';
    int width = 0;
    while (j < pattern.size() && pattern[j] >= '0' && pattern[j] <= '9')
      width = width * 10 + (pattern[j++] - '0');
    std::string digits = std::to_string(index);
    if (static_cast<int>(digits.size()) < width) {
      digits.insert(0, static_cast<std::size_t>(width) - digits.size(), zeros ? '0' : ' ');
    }
    name += digits;
    i = j;  // the 'd'
  }
  return name;
}

}  // namespace sky::app
