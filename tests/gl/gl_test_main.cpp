// gtest main of the GL tests: makes the headless context, or prints why not and exits 77 (ctest: skipped);
// with SKY_REQUIRE_GL=1 in the environment (CI) a missing context is a failure (exit 1) instead.
// --emulate-gl33 caps Mesa at GL 3.3 without KHR_debug, direct state access and clip control, to exercise
// those paths (object labels off, bind-to-edit, the terrain's log depth).
#include "tests/gl/gl_test_context.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>

namespace sky::gl::test {
namespace {

std::optional<HeadlessContext> context;

}  // namespace

HeadlessContext& Context() { return *context; }

}  // namespace sky::gl::test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--emulate-gl33") == 0) {
      setenv("MESA_GL_VERSION_OVERRIDE", "3.3", 1);
      setenv("MESA_EXTENSION_OVERRIDE", "-GL_KHR_debug -GL_ARB_direct_state_access -GL_ARB_clip_control", 1);
    }
  }
  if (GTEST_FLAG_GET(list_tests)) return RUN_ALL_TESTS();  // listing needs no context
  try {
    sky::gl::test::context.emplace();
  } catch (const sky::gl::ContextError& error) {
    const char* required = std::getenv("SKY_REQUIRE_GL");
    if (required != nullptr && std::strcmp(required, "1") == 0) {
      std::fprintf(stderr, "error: SKY_REQUIRE_GL=1 and the GL tests cannot run: %s\n", error.what());
      return 1;
    }
    std::fprintf(stderr, "skipping the GL tests: %s\n", error.what());
    return 77;
  }
  std::printf("GL_RENDERER: %s\nGL_VERSION: %s\nEGL platform: %s\n",
              sky::gl::test::Context().renderer().c_str(), sky::gl::test::Context().version().c_str(),
              sky::gl::test::Context().platform().c_str());
  const int result = RUN_ALL_TESTS();
  sky::gl::test::context.reset();
  return result;
}
