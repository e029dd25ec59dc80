// ProgramCache: programs keyed by their chunk lists and #define set, compiled on first request, so shader
// variants cost nothing until a scene needs them. Reload() rebuilds them all and keeps the last good build
// of each that fails (hot reload).
#pragma once

#include "renderer/gl/program.h"

#include <compare>
#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace sky::gl {

// The version line every program in the cache starts with.
inline constexpr std::string_view kGlslVersion = "#version 330 core\n";

// NAME -> value; each becomes "#define NAME value" ("" for a bare "#define NAME").
using Defines = std::map<std::string, std::string>;

struct ProgramKey {
  std::vector<std::string> vertex;    // chunk paths, in order, after the version line and the defines
  std::vector<std::string> fragment;  // likewise
  Defines defines;
  auto operator<=>(const ProgramKey&) const = default;
};

// "fullscreen.vert.glsl | solid_color.frag.glsl [MIE=1 OZONE]", for labels and messages.
std::string Describe(const ProgramKey& key);

// The text of a chunk by path; throws (std::out_of_range) when there is none.
using ShaderLookup = std::function<std::string(std::string_view path)>;

// The sources of `key`: each stage is "<version>", "<defines>", then its chunks from `lookup`.
ProgramSource AssembleProgram(const ProgramKey& key, const ShaderLookup& lookup);

class ProgramCache {
 public:
  // Reads chunks from the embedded shaders.
  ProgramCache();
  explicit ProgramCache(ShaderLookup lookup);

  // The program for `key`, built on the first request. Throws ShaderError when it does not build, or what
  // the lookup throws for a missing chunk. The reference stays valid (and Reload updates it in place) until
  // Clear() or the cache's destruction.
  const Program& Get(const ProgramKey& key);
  // Rebuilds every cached program from the lookup; one that fails keeps its previous build. Returns the
  // logs of those that failed (empty when all built).
  std::vector<std::string> Reload();
  void Clear() { programs_.clear(); }
  std::size_t size() const noexcept { return programs_.size(); }

 private:
  ShaderLookup lookup_;
  std::map<ProgramKey, Program> programs_;
};

}  // namespace sky::gl
