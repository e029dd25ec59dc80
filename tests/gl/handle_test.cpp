// Move-only handles: copies are impossible, moves leave the source empty, and each object is deleted once.
#include "renderer/gl/buffer.h"
#include "renderer/gl/framebuffer.h"
#include "renderer/gl/program.h"
#include "renderer/gl/query.h"
#include "renderer/gl/texture.h"
#include "renderer/gl/vertex_array.h"
#include "tests/gl/gl_test_context.h"

#include <array>
#include <type_traits>
#include <vector>

namespace sky::gl {
namespace {

using test::GlTest;

std::vector<GLuint> deleted;
void RecordDelete(GLuint id) { deleted.push_back(id); }
using CountingHandle = Handle<RecordDelete>;

template <typename T>
constexpr bool kMoveOnly = !std::is_copy_constructible_v<T> && !std::is_copy_assignable_v<T> &&
                           std::is_nothrow_move_constructible_v<T> && std::is_nothrow_move_assignable_v<T> &&
                           std::is_nothrow_default_constructible_v<T>;
static_assert(kMoveOnly<CountingHandle>);
static_assert(kMoveOnly<Buffer>);
static_assert(kMoveOnly<VertexArray>);
static_assert(kMoveOnly<Texture>);
static_assert(kMoveOnly<Framebuffer>);
static_assert(kMoveOnly<Renderbuffer>);
static_assert(kMoveOnly<Program>);
static_assert(kMoveOnly<Query>);

TEST(HandleTest, DefaultIsEmptyAndDeletesNothing) {
  deleted.clear();
  {
    const CountingHandle handle;
    EXPECT_FALSE(handle);
    EXPECT_EQ(handle.id(), 0u);
  }
  EXPECT_TRUE(deleted.empty());
}

TEST(HandleTest, MovesTransferOwnershipAndDeleteOnce) {
  deleted.clear();
  {
    CountingHandle first(7);
    CountingHandle second(std::move(first));
    EXPECT_EQ(first.id(), 0u);
    EXPECT_EQ(second.id(), 7u);
    CountingHandle third(9);
    third = std::move(second);  // deletes 9, takes 7
    EXPECT_EQ(second.id(), 0u);
    EXPECT_EQ(deleted, std::vector<GLuint>{9});
    auto& alias = third;
    third = std::move(alias);  // self-move keeps the object
    EXPECT_EQ(third.id(), 7u);
  }
  EXPECT_EQ(deleted, (std::vector<GLuint>{9, 7}));
}

TEST(HandleTest, ReleaseGivesUpOwnership) {
  deleted.clear();
  {
    CountingHandle handle(3);
    EXPECT_EQ(handle.Release(), 3u);
    EXPECT_FALSE(handle);
  }
  EXPECT_TRUE(deleted.empty());
}

TEST_F(GlTest, BufferMoveLeavesSourceEmptyAndDestructionDeletes) {
  GLuint id = 0;
  {
    Buffer source = Buffer::Create("test buffer");
    id = source.id();
    ASSERT_NE(id, 0u);
    EXPECT_TRUE(glIsBuffer(id));
    Buffer target = std::move(source);
    EXPECT_FALSE(source);
    EXPECT_EQ(target.id(), id);
    EXPECT_TRUE(glIsBuffer(id));
  }
  EXPECT_FALSE(glIsBuffer(id));
}

TEST_F(GlTest, BufferDataAndBounds) {
  const std::array<float, 4> values{1, 2, 3, 4};
  Buffer buffer = Buffer::Create("test data", std::as_bytes(std::span(values)), GL_STATIC_DRAW);
  EXPECT_EQ(buffer.size_bytes(), sizeof values);
  EXPECT_NO_THROW(buffer.SetSubData(8, std::as_bytes(std::span(values).first(2))));
  EXPECT_THROW(buffer.SetSubData(12, std::as_bytes(std::span(values).first(2))), std::out_of_range);
  buffer.Bind(GL_COPY_READ_BUFFER);
  std::array<float, 4> read{};
  glGetBufferSubData(GL_COPY_READ_BUFFER, 0, sizeof read, read.data());
  glBindBuffer(GL_COPY_READ_BUFFER, 0);
  EXPECT_EQ(read, (std::array<float, 4>{1, 2, 1, 2}));
}

TEST_F(GlTest, EveryKindIsCreatedAndDeleted) {
  GLuint vertex_array = 0;
  GLuint texture = 0;
  GLuint framebuffer = 0;
  GLuint renderbuffer = 0;
  {
    VertexArray v = VertexArray::Create("test vao");
    Texture t = Texture::Create2D("test texture", 4, 4, TextureFormat::kRGBA16F);
    Framebuffer f = Framebuffer::Create("test fbo");
    Renderbuffer r = Renderbuffer::Create("test depth", GL_DEPTH_COMPONENT24, 4, 4);
    vertex_array = v.id();
    texture = t.id();
    framebuffer = f.id();
    renderbuffer = r.id();
    EXPECT_TRUE(glIsVertexArray(vertex_array));
    EXPECT_TRUE(glIsTexture(texture));
    EXPECT_TRUE(glIsFramebuffer(framebuffer));
    EXPECT_TRUE(glIsRenderbuffer(renderbuffer));
    VertexArray v2 = std::move(v);
    Texture t2 = std::move(t);
    Framebuffer f2 = std::move(f);
    Renderbuffer r2 = std::move(r);
    EXPECT_FALSE(v || t || f || r);
    EXPECT_TRUE(v2 && t2 && f2 && r2);
  }
  EXPECT_FALSE(glIsVertexArray(vertex_array));
  EXPECT_FALSE(glIsTexture(texture));
  EXPECT_FALSE(glIsFramebuffer(framebuffer));
  EXPECT_FALSE(glIsRenderbuffer(renderbuffer));
}

TEST_F(GlTest, LabelsAreSetWhereSupported) {
  if (!HasDebugLabels()) GTEST_SKIP() << "no glObjectLabel (GL 4.3 / KHR_debug) in this context";
  const Texture texture = Texture::Create2D("sky-view LUT", 2, 2, TextureFormat::kRGBA16F);
  char label[64] = {};
  GLsizei length = 0;
  glGetObjectLabel(GL_TEXTURE, texture.id(), sizeof label, &length, label);
  EXPECT_STREQ(label, "sky-view LUT");
}

TEST_F(GlTest, CreationRestoresBindings) {
  const Texture bound = Texture::Create2D("bound", 1, 1, TextureFormat::kR32F);
  bound.Bind(0);
  const Texture other = Texture::Create2D("other", 1, 1, TextureFormat::kR32F);
  GLint current = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &current);
  EXPECT_EQ(static_cast<GLuint>(current), bound.id());
  glBindTexture(GL_TEXTURE_2D, 0);
}

}  // namespace
}  // namespace sky::gl
