// gtest main of the GL tests: makes the headless context, or prints why not and exits 77 (ctest: skipped).
// --emulate-gl33 caps Mesa at GL 3.3 without KHR_debug and direct state access, to exercise those paths.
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
      setenv("MESA_EXTENSION_OVERRIDE", "-GL_KHR_debug -GL_ARB_direct_state_access", 1);
    }
  }
  if (GTEST_FLAG_GET(list_tests)) return RUN_ALL_TESTS();  // listing needs no context
  try {
    sky::gl::test::context.emplace();
  } catch (const sky::gl::ContextError& error) {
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
