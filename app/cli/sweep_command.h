// The sequence mode of `skyeditor render` (--sweep): app/cli/sweep_command.cpp.
#pragma once

#include <string>

#include "app/cli/commands.h"
#include "app/cli/scene_options.h"

namespace sky::app {

// Validates the sweep, the frame pattern `output` and the options (exit 2 naming the bad part), then
// renders and writes every frame, printing one progress line each. Exit 1 when a frame fails.
int RunSweepRender(const std::string& preset, const SceneOptions& options, const std::string& sweep,
                   const std::string& output, const CommandContext& context);

}  // namespace sky::app
