// The interface between the C++ renderer and its shaders: every std140 member offset of the SkyParams
// block as the driver lays it out against the C++ struct's offsetof (renderer/sky_params.h), the shared
// constants chunk generated from the C++ values, and the sampler check that turns a sampler without a
// texture (which would read unit 0) into an error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "renderer/gl/embedded_shaders.h"
#include "renderer/gl/program_cache.h"
#include "renderer/sampler_binding.h"
#include "renderer/sky_params.h"
#include "renderer/sky_renderer.h"
#include "tests/gl/gl_test_context.h"

namespace sky::render {
namespace {

using gl::test::GlTest;

gl::ProgramCache RendererCache() {
  return gl::ProgramCache([](std::string_view path) {
    return path == kSharedConstantsChunk ? SharedConstantsGlsl() : std::string(gl::EmbeddedShader(path));
  });
}

// The driver's offset of each active member of the SkyParams block, by name.
std::map<std::string, GLint> BlockOffsets(const gl::Program& program, const char* block_name = "SkyParams") {
  const GLuint block = glGetUniformBlockIndex(program.id(), block_name);
  EXPECT_NE(block, GL_INVALID_INDEX);
  GLint count = 0;
  glGetActiveUniformBlockiv(program.id(), block, GL_UNIFORM_BLOCK_ACTIVE_UNIFORMS, &count);
  std::vector<GLint> indices(static_cast<std::size_t>(count));
  glGetActiveUniformBlockiv(program.id(), block, GL_UNIFORM_BLOCK_ACTIVE_UNIFORM_INDICES, indices.data());
  std::map<std::string, GLint> offsets;
  for (const GLint index : indices) {
    char name[128] = {};
    GLsizei length = 0;
    glGetActiveUniformName(program.id(), static_cast<GLuint>(index), sizeof name, &length, name);
    const GLuint unsigned_index = static_cast<GLuint>(index);
    GLint offset = -1;
    glGetActiveUniformsiv(program.id(), 1, &unsigned_index, GL_UNIFORM_OFFSET, &offset);
    offsets[std::string(name, static_cast<std::size_t>(length))] = offset;
  }
  return offsets;
}

// A std140 block's members are all active (std140 and shared blocks are not pruned), so the driver's
// list must be exactly `members`, at the same offsets, and the block as large as the struct.
void ExpectBlockMatches(const gl::Program& program, const char* block, std::span<const UniformMember> members,
                        std::size_t struct_size) {
  const std::map<std::string, GLint> offsets = BlockOffsets(program, block);
  EXPECT_EQ(offsets.size(), members.size()) << block;
  for (const UniformMember& member : members) {
    const auto it = offsets.find(member.name);
    ASSERT_NE(it, offsets.end()) << member.name << " is not in the GLSL block " << block;
    EXPECT_EQ(static_cast<std::size_t>(it->second), member.offset) << member.name;
  }
  GLint size = 0;
  glGetActiveUniformBlockiv(program.id(), glGetUniformBlockIndex(program.id(), block), GL_UNIFORM_BLOCK_DATA_SIZE,
                            &size);
  EXPECT_EQ(static_cast<std::size_t>(size), struct_size) << block;
}

TEST_F(GlTest, SkyParamsOffsetsMatchTheCppStruct) {
  gl::ProgramCache cache = RendererCache();
  const gl::Program& program =
      cache.Get({{"fullscreen.vert.glsl"},
                 {std::string(kSharedConstantsChunk), "atmosphere_common.glsl", "sky_raymarch.frag.glsl"},
                 {}});
  ExpectBlockMatches(program, "SkyParams", kSkyParamsMembers, sizeof(SkyParams));
}

// The same for the terrain shadow map's block (terrain_shadow.glsl), read by the terrain pass with shadows.
TEST_F(GlTest, ShadowParamsOffsetsMatchTheCppStruct) {
  gl::ProgramCache cache = RendererCache();
  const gl::Program& program =
      cache.Get({{"terrain_shadow.glsl", "terrain_shadow.vert.glsl"}, {"terrain_shadow.frag.glsl"}, {}});
  ExpectBlockMatches(program, "ShadowParams", kShadowParamsMembers, sizeof(ShadowParams));
}

// The generated chunk holds the C++ values exactly (as float), one line each.
TEST(SharedConstants, ChunkHoldsTheCppValues) {
  const std::string glsl = SharedConstantsGlsl();
  for (const auto& [name, value] : {std::pair{"kNearDepthKm", kNearDepthKm}, {"kFarDepthKm", kFarDepthKm}}) {
    const std::string prefix = std::string("const float ") + name + " = ";
    const std::size_t at = glsl.find(prefix);
    ASSERT_NE(at, std::string::npos) << name;
    const double written = std::strtod(glsl.c_str() + at + prefix.size(), nullptr);
    EXPECT_EQ(static_cast<float>(written), static_cast<float>(value)) << name;
  }
}

// Programs list their active samplers (those the variant's code reads), and binding refuses a sampler
// without a texture instead of leaving it on unit 0.
TEST_F(GlTest, ProgramsListTheirActiveSamplersAndEachNeedsATexture) {
  gl::ProgramCache cache = RendererCache();
  const gl::Program& tonemap =
      cache.Get({{"fullscreen.vert.glsl"}, {"tonemap.frag.glsl"}, {{"TONEMAP_ACES", ""}}});
  EXPECT_EQ(tonemap.samplers(), (std::vector<std::string>{"hdr_image"}));
  const gl::Program& composite = cache.Get({{"fullscreen.vert.glsl"},
                                            {std::string(kSharedConstantsChunk), "atmosphere_common.glsl",
                                             "lut_common.glsl", "terrain_albedo.glsl", "aerial_composite.frag.glsl"},
                                            {{"AERIAL_PERSPECTIVE", ""}, {"TRANSMITTANCE_LUT", ""}}});
  std::vector<std::string> samplers = composite.samplers();
  std::sort(samplers.begin(), samplers.end());
  EXPECT_EQ(samplers,
            (std::vector<std::string>{"aerial_inscatter", "aerial_transmittance", "sky_irradiance_lut",
                                      "terrain_distance", "terrain_normal", "transmittance_lut"}));

  const gl::Texture hdr = gl::Texture::Create2D("hdr", 4, 4, gl::TextureFormat::kRGBA32F);
  const SamplerUnits units = [](std::string_view) { return GLuint{3}; };
  tonemap.Use();
  EXPECT_NO_THROW(BindSamplers(
      tonemap, [&](std::string_view) { return &hdr; }, units));
  GLint unit = -1;
  glGetUniformiv(tonemap.id(), tonemap.UniformLocation("hdr_image"), &unit);
  EXPECT_EQ(unit, 3);
  try {
    BindSamplers(
        tonemap, [](std::string_view) { return nullptr; }, units);
    ADD_FAILURE() << "a sampler without a texture was accepted";
  } catch (const gl::GlError& error) {
    EXPECT_NE(std::string(error.what()).find("\"hdr_image\" has no texture"), std::string::npos)
        << error.what();
  }
  const gl::Texture empty;
  EXPECT_THROW(BindSamplers(
                   tonemap, [&](std::string_view) { return &empty; }, units),
               gl::GlError);
}

}  // namespace
}  // namespace sky::render
