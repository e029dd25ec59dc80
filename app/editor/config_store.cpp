// The settings folder and the recent-files list (app/editor/config_store.h).
#include "app/editor/config_store.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

#include <nlohmann/json.hpp>

#include "presets/atomic_file.h"

namespace sky::app {

std::filesystem::path ConfigDirectory() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  if (xdg != nullptr && xdg[0] == '/') return std::filesystem::path(xdg) / "skyeditor";
  const char* home = std::getenv("HOME");
  if (home != nullptr && home[0] != '\0') return std::filesystem::path(home) / ".config" / "skyeditor";
  return {};
}

RecentFiles::RecentFiles(std::filesystem::path file) : file_(std::move(file)) {
  if (file_.empty()) return;
  std::ifstream in(file_);
  if (!in) return;
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json json = nlohmann::json::parse(text.str(), nullptr, false);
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
  const presets::WriteResult written = presets::WriteFileAtomically(file_, nlohmann::json(paths_).dump(2) + "\n");
  return written.Ok() ? std::string() : written.error;
}

}  // namespace sky::app
