// Lookup of embedded shaders by path.
#include "renderer/gl/embedded_shaders.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace sky::gl {

std::string_view EmbeddedShader(std::string_view path) {
  const auto files = EmbeddedShaderFiles();
  const auto it = std::find_if(files.begin(), files.end(),
                               [path](const EmbeddedFile& file) { return file.path == path; });
  if (it == files.end()) {
    throw std::out_of_range("no embedded shader '" + std::string(path) + "' (resources/shaders/" +
                            std::string(path) + " was not there at build time)");
  }
  return it->text;
}

}  // namespace sky::gl
