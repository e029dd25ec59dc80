// A file embedded into the binary at build time (cmake/Embed.cmake): built-in presets, shaders.
#pragma once

#include <span>
#include <string_view>

namespace sky {

struct EmbeddedFile {
  std::string_view path;  // relative to its resource folder, e.g. "earth-clear.json"
  std::string_view text;
};

}  // namespace sky
