// GpuTimer: results arrive a few frames later without waiting, Wait() gives this frame's value, and
// misuse (nesting, End without Begin) throws.
#include "renderer/gl/gpu_timer.h"
#include "renderer/gl/framebuffer.h"
#include "renderer/gl/program_cache.h"
#include "renderer/gl/vertex_array.h"
#include "tests/gl/gl_test_context.h"

#include <stdexcept>

namespace sky::gl {
namespace {

using test::GlTest;

class GpuTimerTest : public GlTest {
 protected:
  void SetUp() override {
    GlTest::SetUp();
    target_.framebuffer.AttachColor(0, target_.color);
    target_.framebuffer.CheckComplete();
  }

  // One "frame": a full-screen pass timed as "solid".
  void Frame(GpuTimer& timer) {
    target_.framebuffer.Bind();
    glViewport(0, 0, 64, 64);
    program_.Use();
    program_.SetVec4("color", 1, 0, 0, 1);
    {
      const auto scope = timer.Measure("solid");
      DrawFullscreenTriangle(empty_);
    }
    Framebuffer::BindDefault();
    glFlush();  // what a buffer swap would do
  }

  struct {
    Texture color = Texture::Create2D("timer target", 64, 64, TextureFormat::kRGBA16F);
    Framebuffer framebuffer = Framebuffer::Create("timer target");
  } target_;
  ProgramCache cache_;
  const Program& program_ = cache_.Get({{"fullscreen.vert.glsl"}, {"solid_color.frag.glsl"}, {}});
  VertexArray empty_ = VertexArray::Create("fullscreen");
};

TEST_F(GpuTimerTest, ResultsArriveWithoutWaiting) {
  GpuTimer timer(4);
  EXPECT_FALSE(timer.LatestMs("solid").has_value());
  constexpr int kMaxFrames = 200;
  int frames = 0;
  while (frames < kMaxFrames && !timer.LatestMs("solid")) {
    Frame(timer);
    timer.Poll();
    ++frames;
  }
  ASSERT_TRUE(timer.LatestMs("solid").has_value()) << "no result after " << kMaxFrames << " frames";
  EXPECT_GE(*timer.LatestMs("solid"), 0.0);
  EXPECT_EQ(timer.LatestMsByPass().count("solid"), 1u);
  EXPECT_FALSE(timer.LatestMs("other").has_value());
}

TEST_F(GpuTimerTest, RingWrapsWithoutPolling) {
  GpuTimer timer(2);
  for (int i = 0; i < 7; ++i) Frame(timer);  // each Begin past the second waits for the oldest query
  ASSERT_TRUE(timer.LatestMs("solid").has_value());
  timer.Wait();
  EXPECT_GE(*timer.LatestMs("solid"), 0.0);
}

TEST_F(GpuTimerTest, WaitGivesEveryFramesValue) {
  GpuTimer timer;
  for (int i = 0; i < 3; ++i) {
    Frame(timer);
    timer.Wait();
    ASSERT_TRUE(timer.LatestMs("solid").has_value());
    EXPECT_GE(*timer.LatestMs("solid"), 0.0);
  }
}

TEST_F(GpuTimerTest, MisuseThrows) {
  GpuTimer timer;
  EXPECT_THROW(timer.End(), std::logic_error);
  timer.Begin("outer");
  EXPECT_THROW(timer.Begin("inner"), std::logic_error);
  timer.End();
  EXPECT_THROW(GpuTimer(0), std::invalid_argument);
}

}  // namespace
}  // namespace sky::gl
