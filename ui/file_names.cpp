// Suggested file names and preset files (ui/file_names.h).
#include "ui/file_names.h"

namespace sky::ui {

std::string FileStemFromName(std::string_view name) {
  std::string stem;
  bool separator = false;
  for (const char c : name) {
    const bool alnum = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (!alnum) {
      separator = !stem.empty();
      continue;
    }
    if (separator) stem.push_back('-');
    separator = false;
    stem.push_back(c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c);
    if (stem.size() >= 64) break;
  }
  return stem.empty() ? "untitled" : stem;
}

std::string_view SuggestedSuffix(FileDialogMode mode) {
  switch (mode) {
    case FileDialogMode::kSaveAs:
      return ".json";
    case FileDialogMode::kExportEnvironment:
      return ".exr";
    case FileDialogMode::kExportCubeMap:
      return "-cube.exr";
    case FileDialogMode::kExportSh:
      return "-sh.json";
    case FileDialogMode::kExportUnreal:
      return ".t3d";
    case FileDialogMode::kOpen:
    case FileDialogMode::kClosed:
      break;
  }
  return {};
}

std::string SuggestedPath(FileDialogMode mode, const std::string& directory, std::string_view preset_name) {
  const std::string_view suffix = SuggestedSuffix(mode);
  if (suffix.empty()) return {};
  std::string path = directory;
  if (!path.empty() && path.back() != '/') path.push_back('/');
  path += FileStemFromName(preset_name);
  path += suffix;
  return path;
}

bool IsPresetFileName(std::string_view file_name) {
  return file_name.ends_with(".json") && !file_name.ends_with(kScreenshotSidecarSuffix);
}

}  // namespace sky::ui
