// `skyeditor render PRESET --sweep POINTER=FROM:TO:COUNT -o 'frames/sky_%04d.png'`: one image per
// value of the sweep (app/io/sweep.h) on one renderer (app/io/sweep_render.h), a progress line per frame.
#include "app/cli/sweep_command.h"

#include "app/io/image_io.h"
#include "app/io/sweep.h"
#include "app/io/sweep_render.h"
#include "renderer/core/scene_fields.h"
#include "renderer/gl/headless_context.h"

namespace sky::app {

int RunSweepRender(const std::string& preset_name, const SceneOptions& options, const std::string& sweep_text,
                   const std::string& output, const CommandContext& context) {
  const auto usage = [&](const std::string& message) {
    context.err << "skyeditor render: --sweep: " << message << "\n";
    return kExitUsage;
  };
  const SweepParse parsed = ParseSweep(sweep_text);
  if (!parsed.sweep) return usage(parsed.error);
  if (const std::string error = CheckFramePattern(output); !error.empty()) return usage("-o " + error);
  if (!ImageFormatFromPath(output)) {
    return usage("-o \"" + output + "\": unknown image extension (use .png, .hdr or .exr)");
  }
  if (IsCube(options)) return usage("a sequence is perspective or equirect frames, not --projection cube");
  if (!CheckSceneSize("render", options, context)) return kExitUsage;
  int exit_code = kExitOk;
  const std::optional<core::Scene> scene = LoadScene("render", preset_name, options, context, &exit_code);
  if (!scene) return exit_code;
  std::optional<gl::HeadlessContext> gl_context;
  if (!MakeContext("render", context, &gl_context)) return kExitFailure;

  presets::Preset preset;
  preset.scene = *scene;
  SweepRender sweep(preset, *parsed.sweep, output, options.width, options.height, ProjectionOf(options));
  try {
    render::SkyRenderer renderer;
    while (!sweep.Done()) {
      const SweepFrame frame = sweep.Step(renderer);
      context.out << sweep.Progress(frame) << std::endl;  // flushed: progress shows while it runs
      if (!frame.result) {
        context.err << "skyeditor render: frame " << frame.index << ": " << frame.result.error() << "; stopped after "
                    << frame.index << " of " << sweep.count() << " frames\n";
        return kExitFailure;
      }
    }
  } catch (const std::exception& exception) {
    context.err << "skyeditor render: rendering failed: " << exception.what() << "\n";
    return kExitFailure;
  }
  context.out << "wrote " << sweep.count() << " frames " << output << " (" << options.width << "x"
              << options.height << ", " << parsed.sweep->pointer << " from "
              << core::FormatNumber(parsed.sweep->from) << " to " << core::FormatNumber(parsed.sweep->to)
              << ")\n";
  return kExitOk;
}

}  // namespace sky::app
