// File names the editor suggests and the file dialog shows: a file stem from the preset's name, the
// default extension of each dialog, and which files are presets (screenshot sidecars, `.shot.json`, are
// not). Pure: no ImGui, no file I/O.
#pragma once

#include <string>
#include <string_view>

#include "ui/editor_panels.h"

namespace sky::ui {

// The suffix of the preset copy saved beside a screenshot (skyeditor-YYYYMMDD-HHMMSS.shot.json): a
// preset, but not one the Open dialog offers.
inline constexpr std::string_view kScreenshotSidecarSuffix = ".shot.json";

// "earth-sunset" for "Earth, sunset": ASCII letters and digits lowercased, every other run of
// characters one '-', none at the ends; "untitled" when nothing is left. At most 64 characters.
std::string FileStemFromName(std::string_view name);

// ".json" for Save As, ".exr" for the environment map, "-cube.exr", "-sh.json", ".t3d"; empty for Open.
std::string_view SuggestedSuffix(FileDialogMode mode);

// The path a dialog opens with: `directory`/stem + suffix, or empty for Open.
std::string SuggestedPath(FileDialogMode mode, const std::string& directory, std::string_view preset_name);

// A file the Open dialog lists as a preset: ends in ".json" but not in kScreenshotSidecarSuffix.
bool IsPresetFileName(std::string_view file_name);

}  // namespace sky::ui
