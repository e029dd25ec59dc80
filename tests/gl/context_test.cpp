// HeadlessContext: the context is OpenGL 3.3 or newer, core profile, and names its renderer.
#include "tests/gl/gl_test_context.h"

namespace sky::gl {
namespace {

using test::GlTest;

TEST_F(GlTest, ContextIsCore33OrNewer) {
  GLint major = 0;
  GLint minor = 0;
  GLint profile = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_GE(major * 10 + minor, 33);
  EXPECT_NE(profile & GL_CONTEXT_CORE_PROFILE_BIT, 0);
  EXPECT_GE(epoxy_gl_version(), 33);
}

TEST_F(GlTest, ContextReportsRendererAndVersion) {
  const HeadlessContext& context = test::Context();
  EXPECT_FALSE(context.renderer().empty());
  EXPECT_FALSE(context.version().empty());
  EXPECT_TRUE(context.platform() == "device" || context.platform() == "surfaceless" ||
              context.platform() == "default")
      << context.platform();
  RecordProperty("gl_renderer", context.renderer());
}

TEST_F(GlTest, SecondDebugContextCoexistsWithTheFirst) {
  GLuint first_buffer = 0;
  glGenBuffers(1, &first_buffer);
  glBindBuffer(GL_ARRAY_BUFFER, first_buffer);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  {
    const HeadlessContext second({.major = 3, .minor = 3, .debug = true});
    EXPECT_EQ(second.platform(), test::Context().platform());
    EXPECT_FALSE(glIsBuffer(first_buffer));  // a separate, unshared context is current now
    GLint flags = 0;
    glGetIntegerv(GL_CONTEXT_FLAGS, &flags);
    EXPECT_NE(flags & GL_CONTEXT_FLAG_DEBUG_BIT, 0);
  }
  test::Context().MakeCurrent();
  EXPECT_TRUE(glIsBuffer(first_buffer));
  glDeleteBuffers(1, &first_buffer);
}

TEST_F(GlTest, ErrorNamesAndChecks) {
  EXPECT_EQ(ErrorName(GL_INVALID_ENUM), "GL_INVALID_ENUM");
  EXPECT_EQ(ErrorName(0x1234), "0x1234");
  glEnable(GL_TEXTURE_2D);  // not a capability in the core profile: GL_INVALID_ENUM
  try {
    CheckErrors("glEnable(GL_TEXTURE_2D)");
    ADD_FAILURE() << "no GL error reported";
  } catch (const GlError& error) {
    EXPECT_STREQ(error.what(), "GL_INVALID_ENUM after glEnable(GL_TEXTURE_2D)");
  }
}

}  // namespace
}  // namespace sky::gl
