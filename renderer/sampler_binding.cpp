// Sampler binding with a check for samplers without a texture (renderer/sampler_binding.h).
#include "renderer/sampler_binding.h"

#include <string>

namespace sky::render {

void BindSamplers(const gl::Program& program, const SamplerTextures& textures, const SamplerUnits& units) {
  for (const std::string& sampler : program.samplers()) {
    const gl::Texture* texture = textures(sampler);
    if (texture == nullptr || !*texture) {
      throw gl::GlError("program " + program.label() + ": sampler \"" + sampler +
                        "\" has no texture to read (it would read texture unit 0)");
    }
    const GLuint unit = units(sampler);
    texture->Bind(unit);
    program.SetInt(sampler, static_cast<GLint>(unit));
  }
  glActiveTexture(GL_TEXTURE0);
}

}  // namespace sky::render
