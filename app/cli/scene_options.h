// What the rendering commands (render, bench) share: the image options (--width, --height,
// --projection, --set), loading a preset with its overrides, and making the headless GL context.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/cli/commands.h"
#include "renderer/core/scene.h"
#include "renderer/gl/headless_context.h"
#include "renderer/sky_params.h"

namespace sky::app {

struct SceneOptions {
  int width = 1280;
  int height = 720;
  std::string projection = "perspective";
  std::vector<std::string> overrides;  // "/json/pointer=value", in order
};

// Adds --width, --height, --projection and the repeatable --set to `command`; `with_cube` also accepts
// --projection cube (six perspective faces, app/io/cube_capture.h).
void AddSceneOptions(CLI::App* command, SceneOptions* options, bool with_cube = false);
render::Projection ProjectionOf(const SceneOptions& options);
// Checks --width x --height against the image limits (renderer/image_limits.h) before any GL work;
// prints "skyeditor NAME: --width W --height H: ..." and returns false when they are too large.
bool CheckSceneSize(const std::string& command_name, const SceneOptions& options,
                    const CommandContext& context);

inline bool IsCube(const SceneOptions& options) { return options.projection == "cube"; }

// Loads `preset` (a path or builtin:NAME), applies the --set overrides and validates the result,
// printing every diagnostic as "PRESET: error: ..." on context.err. Returns the scene, or the exit
// code in `*exit_code` (kExitUsage for a malformed --set, kExitFailure for an invalid preset).
std::optional<core::Scene> LoadScene(const std::string& command_name, const std::string& preset,
                                     const SceneOptions& options, const CommandContext& context,
                                     int* exit_code);

// Makes the headless context in `*gl_context` (it cannot move), or prints
// "skyeditor NAME: no OpenGL context: ..." and returns false.
bool MakeContext(const std::string& command_name, const CommandContext& context,
                 std::optional<gl::HeadlessContext>* gl_context);

}  // namespace sky::app
