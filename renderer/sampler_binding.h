// Points every active sampler of a program at a texture unit and its texture. A sampler left alone reads
// texture unit 0, whatever is there; here one without a texture is an error instead.
#pragma once

#include <functional>
#include <string_view>

#include "renderer/gl/program.h"
#include "renderer/gl/texture.h"

namespace sky::render {

// The texture a sampler reads, by the sampler's name, or nullptr (or an empty texture) when there is none.
using SamplerTextures = std::function<const gl::Texture*(std::string_view sampler)>;
// The unit of a sampler, by name.
using SamplerUnits = std::function<GLuint(std::string_view sampler)>;

// For each of program.samplers(): binds its texture to its unit and sets the uniform; throws gl::GlError
// naming the program and the sampler when `textures` has none for it. The program must be in use.
void BindSamplers(const gl::Program& program, const SamplerTextures& textures, const SamplerUnits& units);

}  // namespace sky::render
