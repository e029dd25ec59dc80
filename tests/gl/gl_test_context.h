// The headless context the GL tests share, and a fixture that fails a test leaving GL errors behind.
#pragma once

#include "renderer/gl/gl.h"
#include "renderer/gl/headless_context.h"

#include <gtest/gtest.h>

namespace sky::gl::test {

// The context gl_test_main.cpp made before running the tests.
HeadlessContext& Context();

class GlTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_NO_THROW(CheckErrors("an earlier test")); }
  void TearDown() override { EXPECT_NO_THROW(CheckErrors("the test")); }
};

}  // namespace sky::gl::test
