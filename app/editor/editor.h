// The interactive editor: a GLFW window with an OpenGL 3.3 core context, the scene drawn behind an
// ImGui inspector, camera and sun controls, the preset workflow, captures, and the test-only options
// (--frames, --screenshot, --script) that let it run under xvfb-run and exit by itself.
#pragma once

#include <string>

#include "app/command.h"

namespace sky::app {

struct EditorOptions {
  std::string preset;  // a file or builtin:NAME; empty opens the default built-in
  int width = 1280;    // window size (screen coordinates)
  int height = 720;
  int frames = 0;           // > 0: render this many frames, then (after --screenshot) exit 0
  std::string screenshot;   // with frames: the viewport (no UI) as PNG at the window's size
  std::string script;       // a file of editor commands run one per frame (docs/cli.md), then exit
};

// Runs the editor until the window closes (or the frames/script end). Returns the exit code;
// failures to start (no display, no GL 3.3) print one line on context.err and return kExitFailure.
int RunEditor(const EditorOptions& options, const CommandContext& context);

}  // namespace sky::app
