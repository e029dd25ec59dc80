// Rendering through the wrappers: the full-screen solid-colour pass into RGBA32F reads back exactly,
// uniform blocks reach the shader, textures round-trip, and incomplete framebuffers throw naming the status.
#include "renderer/gl/embedded_shaders.h"
#include "renderer/gl/framebuffer.h"
#include "renderer/gl/program_cache.h"
#include "renderer/gl/readback.h"
#include "renderer/gl/texture.h"
#include "renderer/gl/uniform_buffer.h"
#include "renderer/gl/vertex_array.h"
#include "tests/gl/gl_test_context.h"

#include <gmock/gmock.h>

#include <array>
#include <cstddef>
#include <vector>

namespace sky::gl {
namespace {

using test::GlTest;
using ::testing::Each;
using ::testing::HasSubstr;

constexpr int kWidth = 37;  // odd sizes catch row-stride mistakes
constexpr int kHeight = 23;

// Counts the pixels of an RGBA image that differ from `rgba`.
int Mismatches(const std::vector<float>& pixels, const std::array<float, 4>& rgba) {
  int count = 0;
  for (std::size_t i = 0; i < pixels.size(); i += 4) {
    for (std::size_t c = 0; c < 4; ++c) {
      if (pixels[i + c] != rgba[c]) {
        ++count;
        break;
      }
    }
  }
  return count;
}

struct Target {
  Texture color;
  Framebuffer framebuffer;
};

Target MakeTarget(TextureFormat format) {
  Target target{Texture::Create2D("test colour", kWidth, kHeight, format),
                Framebuffer::Create("test target")};
  target.framebuffer.AttachColor(0, target.color);
  target.framebuffer.CheckComplete();
  return target;
}

TEST_F(GlTest, SolidColorPassReadsBackExactly) {
  ProgramCache cache;
  const Program& program = cache.Get({{"fullscreen.vert.glsl"}, {"solid_color.frag.glsl"}, {}});
  const VertexArray empty = VertexArray::Create("fullscreen");
  const Target target = MakeTarget(TextureFormat::kRGBA32F);
  // Values a half- or 8-bit path would round, and one above 1 that a clamp would cut.
  const std::array<float, 4> color{0.1234567f, 3.75f, 1e-5f, 0.333333343f};

  target.framebuffer.Bind();
  glViewport(0, 0, kWidth, kHeight);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  program.Use();
  ASSERT_TRUE(program.SetVec4("color", color[0], color[1], color[2], color[3]));
  DrawFullscreenTriangle(empty);
  Framebuffer::BindDefault();

  const std::vector<float> pixels = ReadPixelsRgba(target.framebuffer, 0, 0, 0, kWidth, kHeight);
  ASSERT_EQ(pixels.size(), std::size_t{kWidth * kHeight * 4});
  EXPECT_EQ(Mismatches(pixels, color), 0);
  EXPECT_EQ(Mismatches(ReadTextureRgba(target.color), color), 0);
}

struct alignas(16) TestBlock {
  std::array<float, 4> color;  // linear RGBA, unitless
  float scale;                 // multiplies color
  float padding[3];
};
static_assert(sizeof(TestBlock) == 32 && offsetof(TestBlock, scale) == 16);

const char kBlockFragment[] =
    "layout(std140) uniform TestBlock {\n"
    "  vec4 color;\n"
    "  float scale;\n"
    "} block;\n"
    "out vec4 frag_color;\n"
    "void main() { frag_color = block.color * block.scale; }\n";

TEST_F(GlTest, UniformBlockReachesTheShader) {
  ProgramCache cache([](std::string_view path) {
    return path == "block.frag.glsl" ? std::string(kBlockFragment) : std::string(EmbeddedShader(path));
  });
  const Program& program = cache.Get({{"fullscreen.vert.glsl"}, {"block.frag.glsl"}, {}});
  auto uniforms = UniformBuffer<TestBlock>::Create("test block", {{0.25f, 0.5f, 1.0f, 2.0f}, 1.0f, {}});
  uniforms.Update({{0.25f, 0.5f, 1.0f, 2.0f}, 2.0f, {}});
  constexpr GLuint kBinding = 3;
  ASSERT_TRUE(BindUniformBlock(program, "TestBlock", kBinding, uniforms));
  EXPECT_FALSE(program.BindUniformBlock("NoSuchBlock", kBinding));

  const VertexArray empty = VertexArray::Create("fullscreen");
  const Target target = MakeTarget(TextureFormat::kRGBA32F);
  target.framebuffer.Bind();
  glViewport(0, 0, kWidth, kHeight);
  program.Use();
  DrawFullscreenTriangle(empty);
  EXPECT_EQ(
      Mismatches(ReadPixelsRgba(target.framebuffer, 0, 0, 0, kWidth, kHeight), {0.5f, 1.0f, 2.0f, 4.0f}), 0);
  Framebuffer::BindDefault();
}

TEST_F(GlTest, UniformBlockSizeMismatchThrows) {
  ProgramCache cache([](std::string_view path) {
    return path == "block.frag.glsl" ? std::string(kBlockFragment) : std::string(EmbeddedShader(path));
  });
  const Program& program = cache.Get({{"fullscreen.vert.glsl"}, {"block.frag.glsl"}, {}});
  try {
    program.BindUniformBlock("TestBlock", 0, 64);
    ADD_FAILURE() << "no GlError";
  } catch (const GlError& error) {
    EXPECT_THAT(error.what(), HasSubstr("'TestBlock'"));
    EXPECT_THAT(error.what(), HasSubstr("64 bytes in C++"));
  }
}

TEST_F(GlTest, TexturesRoundTrip) {
  std::vector<float> rgba(static_cast<std::size_t>(3 * 2 * 4));
  for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = 0.5f + static_cast<float>(i);
  Texture rgba32 = Texture::Create2D("rgba32f", 3, 2, TextureFormat::kRGBA32F);
  rgba32.Upload(rgba);
  EXPECT_EQ(ReadTextureRgba(rgba32), rgba);
  EXPECT_THROW(rgba32.Upload(std::vector<float>(5)), std::invalid_argument);

  Texture r32 = Texture::Create2D("r32f", 2, 2, TextureFormat::kR32F);
  r32.Upload(std::vector<float>{1.5f, -2.0f, 1e6f, 0.0f});
  EXPECT_EQ(ReadTextureRgba(r32),
            (std::vector<float>{1.5f, 0, 0, 1, -2, 0, 0, 1, 1e6f, 0, 0, 1, 0, 0, 0, 1}));

  std::vector<float> volume(static_cast<std::size_t>(2 * 2 * 3 * 4));
  for (std::size_t i = 0; i < volume.size(); ++i) volume[i] = static_cast<float>(i) * 0.25f;  // exact in half
  Texture half3d = Texture::Create3D("rgba16f volume", 2, 2, 3, TextureFormat::kRGBA16F);
  half3d.Upload(volume);
  EXPECT_EQ(ReadTextureRgba(half3d), volume);
  EXPECT_THROW(Texture::Create2D("empty", 0, 4, TextureFormat::kR16F), std::invalid_argument);
}

TEST_F(GlTest, SliceOfA3DTextureIsARenderTarget) {
  ProgramCache cache;
  const Program& program = cache.Get({{"fullscreen.vert.glsl"}, {"solid_color.frag.glsl"}, {}});
  const VertexArray empty = VertexArray::Create("fullscreen");
  const Texture volume = Texture::Create3D("froxels", 4, 4, 3, TextureFormat::kRGBA32F);
  Framebuffer framebuffer = Framebuffer::Create("froxel slice");
  glViewport(0, 0, 4, 4);
  program.Use();
  for (int layer = 0; layer < 3; ++layer) {
    framebuffer.AttachColorLayer(0, volume, layer);
    framebuffer.CheckComplete();
    framebuffer.Bind();
    program.SetVec4("color", static_cast<float>(layer), 0, 0, 1);
    DrawFullscreenTriangle(empty);
  }
  Framebuffer::BindDefault();
  const std::vector<float> texels = ReadTextureRgba(volume);
  for (int layer = 0; layer < 3; ++layer) {
    const auto begin = texels.begin() + layer * 4 * 4 * 4;
    EXPECT_EQ(Mismatches({begin, begin + 4 * 4 * 4}, {static_cast<float>(layer), 0, 0, 1}), 0)
        << "layer " << layer;
  }
  EXPECT_THROW(framebuffer.AttachColorLayer(0, volume, 3), std::out_of_range);
}

TEST_F(GlTest, IncompleteFramebufferThrowsNamingTheStatus) {
  const Framebuffer empty = Framebuffer::Create("no attachments");
  EXPECT_EQ(empty.Status(), static_cast<GLenum>(GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT));
  try {
    empty.CheckComplete();
    ADD_FAILURE() << "no GlError";
  } catch (const GlError& error) {
    EXPECT_STREQ(error.what(),
                 "framebuffer 'no attachments' is incomplete: GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT");
  }

  Framebuffer wrong = Framebuffer::Create("depth as colour");
  const Renderbuffer depth = Renderbuffer::Create("depth", GL_DEPTH_COMPONENT24, 8, 8);
  wrong.AttachRenderbuffer(GL_COLOR_ATTACHMENT0, depth);
  try {
    wrong.CheckComplete();
    ADD_FAILURE() << "no GlError";
  } catch (const GlError& error) {
    EXPECT_THAT(error.what(), HasSubstr("GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT"));
  }
}

TEST_F(GlTest, FramebufferWithDepthIsComplete) {
  Target target = MakeTarget(TextureFormat::kRGBA16F);
  const Renderbuffer depth = Renderbuffer::Create("depth", GL_DEPTH_COMPONENT24, kWidth, kHeight);
  target.framebuffer.AttachRenderbuffer(GL_DEPTH_ATTACHMENT, depth);
  EXPECT_NO_THROW(target.framebuffer.CheckComplete());
}

}  // namespace
}  // namespace sky::gl
