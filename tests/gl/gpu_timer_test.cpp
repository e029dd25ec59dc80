// GpuTimer: results arrive a few frames later without waiting, Wait() gives this frame's value, more
// work measures longer, a measurement fits inside the wall time of its finished span, and misuse
// (nesting, End without Begin) throws.
#include "renderer/gl/gpu_timer.h"
#include "renderer/gl/embedded_shaders.h"
#include "renderer/gl/framebuffer.h"
#include "renderer/gl/program_cache.h"
#include "renderer/gl/vertex_array.h"
#include "tests/gl/gl_test_context.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <vector>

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

// A fragment shader of a few thousand flops a pixel: a draw of it at 256 x 256 costs milliseconds on a
// CPU rasterizer, microseconds on a GPU.
Program HeavyProgram() {
  const std::string fragment = R"(
out vec4 color;
uniform int iterations;
void main() {
  vec2 p = gl_FragCoord.xy * 0.001;
  for (int i = 0; i < iterations; ++i) p = vec2(sin(p.x * 1.7 + p.y), cos(p.y * 1.3 - p.x));
  color = vec4(p, 0.0, 1.0);
}
)";
  ProgramSource source;
  source.label = "heavy";
  source.vertex = {{"<version>", "#version 330 core\n"},
                   {"fullscreen.vert.glsl", std::string(EmbeddedShader("fullscreen.vert.glsl"))}};
  source.fragment = {{"<version>", "#version 330 core\n"}, {"<heavy>", fragment}};
  return BuildProgram(source);
}

// The median over 5 frames of the time of `draws` heavy full-screen draws at 256 x 256 measured as one
// pass, and the median wall time of the same spans (Begin to a finished Wait).
std::pair<double, double> MeasureDraws(int draws, int iterations) {
  Texture color = Texture::Create2D("heavy target", 256, 256, TextureFormat::kRGBA16F);
  Framebuffer framebuffer = Framebuffer::Create("heavy target");
  framebuffer.AttachColor(0, color);
  framebuffer.CheckComplete();
  const Program program = HeavyProgram();
  VertexArray empty = VertexArray::Create("fullscreen");
  GpuTimer timer;
  std::vector<double> gpu;
  std::vector<double> wall;
  for (int frame = 0; frame < 6; ++frame) {
    framebuffer.Bind();
    glViewport(0, 0, 256, 256);
    program.Use();
    glUniform1i(program.UniformLocation("iterations"), iterations);
    glFinish();
    const auto start = std::chrono::steady_clock::now();
    {
      const auto scope = timer.Measure("heavy");
      for (int i = 0; i < draws; ++i) DrawFullscreenTriangle(empty);
    }
    timer.Wait();
    const double wall_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    Framebuffer::BindDefault();
    if (frame == 0) continue;  // the first query of a context may count from time 0
    gpu.push_back(*timer.LatestMs("heavy"));
    wall.push_back(wall_ms);
  }
  std::sort(gpu.begin(), gpu.end());
  std::sort(wall.begin(), wall.end());
  return {gpu[gpu.size() / 2], wall[wall.size() / 2]};
}

// Eight heavy draws measure more than twice as long as one (measured on llvmpipe: 1.8 ms and 13.9 ms;
// wall 10 ms and 82 ms: llvmpipe's queries see part of its deferred rasterization), and every measurement
// lies within the wall time of its span (Begin to the end of Wait, which waits for the GPU to finish it).
TEST_F(GpuTimerTest, MoreWorkMeasuresLongerAndWithinTheWallTime) {
  const auto [one_gpu, one_wall] = MeasureDraws(1, 100);
  const auto [many_gpu, many_wall] = MeasureDraws(8, 100);
  std::printf("1 draw: GPU %.3f ms, wall %.3f ms; 8 draws: GPU %.3f ms, wall %.3f ms\n", one_gpu, one_wall,
              many_gpu, many_wall);
  EXPECT_GT(one_gpu, 0.0);
  EXPECT_GT(many_gpu, 2.0 * one_gpu);
  EXPECT_LE(one_gpu, one_wall);
  EXPECT_LE(many_gpu, many_wall);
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
