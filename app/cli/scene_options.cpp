// Shared options and scene loading of the rendering commands; see scene_options.h.
#include "app/cli/scene_options.h"

#include "presets/builtin_presets.h"
#include "presets/overrides.h"
#include "renderer/image_limits.h"

namespace sky::app {

void AddSceneOptions(CLI::App* command, SceneOptions* options, bool with_cube) {
  command->add_option("--width", options->width, "Image width in pixels")
      ->check(DecimalInteger())
      ->check(CLI::Range(1, render::kMaxImageDimension))
      ->capture_default_str();
  command->add_option("--height", options->height, "Image height in pixels")
      ->check(DecimalInteger())
      ->check(CLI::Range(1, render::kMaxImageDimension))
      ->capture_default_str();
  command
      ->add_option("--projection", options->projection,
                   with_cube ? "perspective (the preset's camera), equirect or cube (six faces, --width each)"
                             : "perspective (the preset's camera) or equirect")
      ->check(with_cube ? CLI::IsMember({"perspective", "equirect", "cube"}) : CLI::IsMember({"perspective", "equirect"}))
      ->capture_default_str();
  command
      ->add_option("--set", options->overrides,
                   "Override a preset field: /json/pointer=value (JSON, or a bare word as a string); "
                   "repeatable")
      ->type_name("POINTER=VALUE")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->allow_extra_args(false);
}

bool CheckSceneSize(const std::string& command_name, const SceneOptions& options, const CommandContext& context) {
  const std::string error = render::CheckImageSize(options.width, options.height);
  if (error.empty()) return true;
  context.err << "skyeditor " << command_name << ": --width " << options.width << " --height " << options.height
              << ": " << error << "\n";
  return false;
}

render::Projection ProjectionOf(const SceneOptions& options) {
  return options.projection == "equirect" ? render::Projection::kEquirect : render::Projection::kPerspective;
}

std::optional<core::Scene> LoadScene(const std::string& command_name, const std::string& preset,
                                     const SceneOptions& options, const CommandContext& context,
                                     int* exit_code) {
  std::vector<presets::Override> overrides;
  for (const std::string& text : options.overrides) {
    const std::optional<presets::Override> parsed = presets::ParseOverride(text);
    if (!parsed) {
      context.err << "skyeditor " << command_name << ": --set " << text << ": expected /json/pointer=value\n";
      *exit_code = kExitUsage;
      return std::nullopt;
    }
    overrides.push_back(*parsed);
  }
  presets::LoadResult loaded = presets::LoadPreset(preset);
  if (loaded.Ok() && !overrides.empty()) loaded = presets::ApplyOverrides(*loaded.preset, overrides);
  for (const presets::Diagnostic& diagnostic : loaded.diagnostics) {
    context.err << preset << ": " << presets::SeverityName(diagnostic.severity) << ": " << diagnostic.ToString()
                << "\n";
  }
  if (!loaded.Ok()) {
    *exit_code = kExitFailure;
    return std::nullopt;
  }
  *exit_code = kExitOk;
  return loaded.preset->scene;
}

bool MakeContext(const std::string& command_name, const CommandContext& context,
                 std::optional<gl::HeadlessContext>* gl_context) {
  try {
    gl_context->emplace();
    return true;
  } catch (const gl::ContextError& error) {
    context.err << "skyeditor " << command_name << ": no OpenGL context: " << error.what() << "\n";
    return false;
  }
}

}  // namespace sky::app
