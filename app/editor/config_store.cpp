// The settings folder and the recent-files list (app/editor/config_store.h).
#include "app/editor/config_store.h"

#include <algorithm>
#include <cstdlib>
#include <system_error>

#include <nlohmann/json.hpp>

#include "presets/atomic_file.h"
#include "presets/file_reader.h"
#include "renderer/core/scene_fields.h"

namespace sky::app {
namespace {

bool IsUtf8(const std::string& text) {
  try {
    (void)nlohmann::json(text).dump();
    return true;
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

}  // namespace

std::filesystem::path ConfigDirectory() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  if (xdg != nullptr && xdg[0] == '/') return std::filesystem::path(xdg) / "skyeditor";
  const char* home = std::getenv("HOME");
  if (home != nullptr && home[0] != '\0') return std::filesystem::path(home) / ".config" / "skyeditor";
  return {};
}

RecentFiles::RecentFiles(std::filesystem::path file) : file_(std::move(file)) {
  if (file_.empty()) return;
  // The guarded reader: a FIFO, a device or a link to one, or a huge file is refused, not read.
  const presets::ReadResult read = presets::ReadRegularFile(file_, kMaxRecentFilesBytes, "a recent-files list");
  if (!read.Ok()) return;
  // nlohmann's parser is iterative and its dump is never called on this value, so depth is harmless.
  const nlohmann::json json = nlohmann::json::parse(read.text, nullptr, false);
  if (!json.is_array()) return;
  for (const nlohmann::json& entry : json) {
    if (entry.is_string() && paths_.size() < kMaxRecentFiles) paths_.push_back(entry.get<std::string>());
  }
}

std::string RecentFiles::Add(const std::string& path) {
  std::error_code error;
  std::filesystem::path absolute = std::filesystem::absolute(path, error);
  const std::string entry = error ? path : absolute.lexically_normal().string();
  paths_.erase(std::remove(paths_.begin(), paths_.end(), entry), paths_.end());
  paths_.insert(paths_.begin(), entry);
  if (paths_.size() > kMaxRecentFiles) paths_.resize(kMaxRecentFiles);
  if (file_.empty()) return {};
  std::filesystem::create_directories(file_.parent_path(), error);
  // JSON holds UTF-8 text only: a path that is not UTF-8 stays in the menu for this session but is
  // not written (nlohmann's dump would throw on it).
  nlohmann::json list = nlohmann::json::array();
  for (const std::string& item : paths_) {
    if (IsUtf8(item)) list.push_back(item);
  }
  const presets::WriteResult written = presets::WriteFileAtomically(file_, list.dump(2) + "\n");
  return written.Ok() ? std::string() : written.error;
}

std::optional<std::set<std::string>> ReadOpenSections(const std::filesystem::path& file) {
  if (file.empty()) return std::nullopt;
  const presets::ReadResult read =
      presets::ReadRegularFile(file, kMaxRecentFilesBytes, "the inspector's settings");
  if (!read.Ok()) return std::nullopt;
  const nlohmann::json json = nlohmann::json::parse(read.text, nullptr, false);
  if (!json.is_object() || !json.contains("open_sections") || !json["open_sections"].is_array())
    return std::nullopt;
  const auto sections = core::SceneSections();
  std::set<std::string> open;
  for (const nlohmann::json& entry : json["open_sections"]) {
    if (!entry.is_string()) continue;
    const std::string name = entry.get<std::string>();
    if (std::find(sections.begin(), sections.end(), name) != sections.end()) open.insert(name);
  }
  return open;
}

std::string WriteOpenSections(const std::filesystem::path& file, const std::set<std::string>& sections) {
  if (file.empty()) return {};
  std::error_code error;
  std::filesystem::create_directories(file.parent_path(), error);
  nlohmann::json json = {{"open_sections", nlohmann::json::array()}};
  for (const std::string& section : sections) json["open_sections"].push_back(section);
  const presets::WriteResult written = presets::WriteFileAtomically(file, json.dump(2) + "\n");
  return written.Ok() ? std::string() : written.error;
}

}  // namespace sky::app
