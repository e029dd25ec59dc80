// The .glsl files of resources/shaders, embedded into the binary at build time (target sky_shaders).
#pragma once

#include "resources/embedded_file.h"

#include <span>
#include <string_view>

namespace sky::gl {

// Every embedded shader; paths are relative to resources/shaders ("fullscreen.vert.glsl"). Defined in the
// source cmake/EmbedFiles.cmake generates.
std::span<const EmbeddedFile> EmbeddedShaderFiles();

// The text of embedded shader `path`; throws std::out_of_range naming `path` when there is none.
std::string_view EmbeddedShader(std::string_view path);

}  // namespace sky::gl
