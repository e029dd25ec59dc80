// `skyeditor bench PRESET`: renders warm-up frames then N timed frames headless and prints the median GPU
// time of each pass and of the frame, the wall time per frame, and which passes ran; --floor times a bare
// full-screen pass; --cold rebuilds every LUT each frame (the cost of a frame after an atmosphere change).
#include <algorithm>
#include <iomanip>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "app/analysis/frame_timing.h"
#include "app/cli/commands.h"
#include "app/cli/scene_options.h"
#include "renderer/gl/framebuffer.h"
#include "renderer/gl/gl.h"
#include "renderer/gl/gpu_timer.h"
#include "renderer/gl/headless_context.h"
#include "renderer/gl/program_cache.h"
#include "renderer/gl/texture.h"
#include "renderer/gl/vertex_array.h"
#include "renderer/sky_renderer.h"

namespace sky::app {
namespace {

struct BenchOptions : SceneOptions {
  std::string preset;
  int frames = 20;
  int warmup = 3;
  bool json = false;
  bool floor = false;
  bool cold = false;
  bool moving = false;
  bool turning = false;
  bool pass_wall = false;
};

// The floor under any sky pass: one full-screen triangle that only writes a colour into an RGBA32F target
// of the bench's size (solid_color.frag.glsl), timed as the pass "floor".
FrameTimes RunFloor(const BenchOptions& options) {
  gl::ProgramCache programs;
  const gl::Program& program = programs.Get({{"fullscreen.vert.glsl"}, {"solid_color.frag.glsl"}, {}});
  const gl::VertexArray empty = gl::VertexArray::Create("bench floor fullscreen");
  const gl::Texture target_texture =
      gl::Texture::Create2D("bench floor hdr", options.width, options.height, gl::TextureFormat::kRGBA32F);
  gl::Framebuffer target = gl::Framebuffer::Create("bench floor target");
  target.AttachColor(0, target_texture);
  target.CheckComplete();
  gl::GpuTimer timer;
  if (options.pass_wall) timer.set_clock(gl::GpuTimer::Clock::kWallBetweenFinishes);
  return RunFrames(
      options.warmup, options.frames, timer,
      [&](int) {
        glDisable(GL_BLEND);
        glDisable(GL_DEPTH_TEST);
        glViewport(0, 0, options.width, options.height);
        target.Bind();
        program.Use();
        {
          const auto scope = timer.Measure("floor");
          program.SetVec4("color", 0.25f, 0.5f, 1.0f, 1.0f);
          gl::DrawFullscreenTriangle(empty);
        }
        gl::Framebuffer::BindDefault();
      },
      [] {
        return render::FrameReport{{"floor"}, {}, "floor"};
      });
}

nlohmann::json ReportJson(const render::FrameReport& report) {
  return {{"ran", report.ran}, {"skipped", report.skipped}, {"variant_key", report.variant_key}};
}

std::string Joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : " ") + name;
  return text.empty() ? "none" : text;
}

std::string Ms(double ms) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(3) << ms << " ms";
  return text.str();
}

int Run(const BenchOptions& options, const CommandContext& context) {
  const auto fail = [&](const std::string& message) {
    context.err << "skyeditor bench: " << message << "\n";
    return kExitFailure;
  };
  if (!CheckSceneSize("bench", options, context)) return kExitUsage;
  if (options.preset.empty() && !options.floor) {
    context.err << "skyeditor bench: a PRESET is required (or --floor)\n";
    return kExitUsage;
  }

  // With --floor a preset is optional; one that is given must still load.
  std::optional<core::Scene> scene;
  if (!options.preset.empty()) {
    int exit_code = kExitOk;
    scene = LoadScene("bench", options.preset, options, context, &exit_code);
    if (!scene) return exit_code;
  }
  const render::Projection projection = ProjectionOf(options);
  std::optional<gl::HeadlessContext> gl_context;
  if (!MakeContext("bench", context, &gl_context)) return kExitFailure;

  FrameTimes result;
  int view_samples = 0;
  int light_samples = 0;
  try {
    if (options.floor) {
      result = RunFloor(options);
    } else {
      render::SkyRenderer renderer;
      if (options.pass_wall) renderer.timer().set_clock(gl::GpuTimer::Clock::kWallBetweenFinishes);
      result = RunFrames(
          options.warmup, options.frames, renderer.timer(),
          [&](int frame) {
            if (options.cold) renderer.InvalidateLuts();
            core::Scene frame_scene = *scene;
            // --moving: the camera moves by a millionth of its distance from the origin (at least 1 mm)
            // every other frame, so the view-dependent LUTs are rebuilt as while the user flies.
            if (options.moving && frame % 2 == 1) {
              frame_scene.camera.position_km.x += 1e-6 * std::max(1.0, glm::length(frame_scene.camera.position_km));
            }
            // --turning: the view turns by 0.01 degrees every other frame, as while the user looks around:
            // the terrain's mesh, its shadow map and the aerial-perspective volume are redrawn.
            if (options.turning && frame % 2 == 1) frame_scene.camera.yaw_deg += 0.01;
            renderer.Render(frame_scene, options.width, options.height, projection);
          },
          [&] { return renderer.report(); });
      view_samples = renderer.info().view_samples;
      light_samples = renderer.info().light_samples;
    }
  } catch (const std::exception& error) {
    return fail(std::string("benchmark failed: ") + error.what());
  }

  const std::string method = options.floor ? "floor" : render::MethodName(scene->render.method);
  const char* const timing =
      options.pass_wall
          ? "frame_ms: GL_TIMESTAMP before the frame and after its glFinish; passes: steady clock between a "
            "glFinish before and after each pass (the frame serialised); wall_ms: steady clock over the frame; "
            "medians"
          : "frame_ms: GL_TIMESTAMP before the frame and after its glFinish; passes: GL_TIME_ELAPSED per pass; "
            "wall_ms: steady clock over the same span; medians";
  if (options.json) {
    nlohmann::json report = {
        {"preset", options.preset},
        {"width", options.width},
        {"height", options.height},
        {"projection", options.floor ? "none" : render::ProjectionName(projection)},
        {"frames", options.frames},
        {"warmup", options.warmup},
        {"method", method},
        {"view_samples", view_samples},
        {"light_samples", light_samples},
        {"renderer", gl_context->renderer()},
        {"frame_ms", result.frame_ms},
        {"wall_ms", result.wall_ms},
        {"passes", result.passes_ms},
        {"timing", timing},
        {"cold", options.cold},
        {"moving", options.moving},
        {"turning", options.turning},
        {"pass_wall", options.pass_wall},
    };
    nlohmann::json reports = nlohmann::json::array();
    for (const render::FrameReport& report : result.reports) reports.push_back(ReportJson(report));
    report["frame_reports"] = std::move(reports);
    context.out << report.dump(2) << "\n";
    return kExitOk;
  }

  if (options.floor) {
    context.out << "bench floor: " << options.width << "x" << options.height
                << " full-screen pass writing one colour into RGBA32F";
  } else {
    context.out << "bench " << options.preset << ": " << options.width << "x" << options.height << " "
                << render::ProjectionName(projection) << ", method " << method << ", " << view_samples
                << " view samples, " << light_samples << " light samples"
                << (options.cold ? ", cold LUTs" : "") << (options.moving ? ", moving camera" : "")
                << (options.turning ? ", turning camera" : "");
  }
  context.out << "; " << options.frames << " frames after " << options.warmup << " warm-up\n";
  context.out << "frame (GPU, median): " << Ms(result.frame_ms)
              << "; wall per frame (median): " << Ms(result.wall_ms) << "\n";
  context.out << (options.pass_wall ? "passes (wall between glFinish, median):" : "passes (GPU, median):");
  for (const auto& [pass, ms] : result.passes_ms) context.out << " " << pass << " " << Ms(ms);
  context.out << "\n";
  if (!options.floor && !result.reports.empty()) {
    const render::FrameReport& last = result.reports.back();
    context.out << "last frame: ran " << Joined(last.ran) << "; skipped " << Joined(last.skipped)
                << "; variant " << last.variant_key << "\n";
  }
  context.out << "GL_RENDERER: " << gl_context->renderer() << "\n";
  return kExitOk;
}

}  // namespace

Command RegisterBenchCommand(CLI::App& root) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* command =
      root.add_subcommand("bench", "Time a preset's frames headless: median GPU time per pass and per frame");
  command->add_option("preset", options->preset, "Preset file, or builtin:NAME (optional with --floor)")
      ->type_name("PRESET");
  AddSceneOptions(command, options.get());
  command->add_option("--frames", options->frames, "Timed frames")
      ->check(DecimalInteger())
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  command->add_option("--warmup", options->warmup, "Untimed frames first (shader compiles, caches)")
      ->check(DecimalInteger())
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  command->add_flag("--json", options->json, "Print one JSON object instead of text");
  command->add_flag("--cold", options->cold,
                    "Rebuild every LUT of the LUT method each frame, as after an atmosphere change");
  command->add_flag("--moving", options->moving,
                    "Move the camera every frame (by a millimetre), as while flying: view-dependent LUTs rebuild");
  command->add_flag("--turning", options->turning,
                    "Turn the camera every frame (by 0.01 deg), as while looking around: the terrain's mesh, its "
                    "shadow map and the aerial-perspective volume redraw");
  command->add_flag("--pass-wall", options->pass_wall,
                    "Time each pass by the wall clock between a glFinish before and one after it (the frame "
                    "serialised; CPU work such as the terrain mesh is timed too): a software rasterizer such as "
                    "llvmpipe runs a pass's draws at a later flush, so its GL_TIME_ELAPSED queries mislead");
  command->add_flag("--floor", options->floor,
                    "Time the bare full-screen pass (one colour into RGBA32F) instead of the preset");
  command->footer(
      "Frame time: GL_TIMESTAMP queries around each frame ending in glFinish; wall time over the same span. "
      "Exit codes: 0 measured, 1 the preset or the benchmark failed, 2 bad command line.");
  return {command, [options](const CommandContext& context) { return Run(*options, context); }};
}

}  // namespace sky::app
