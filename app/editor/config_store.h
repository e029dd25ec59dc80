// The editor's settings folder ($XDG_CONFIG_HOME/skyeditor, else ~/.config/skyeditor): the list of
// recently used preset files and ImGui's layout file live there, never in the working directory.
#pragma once

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace sky::app {

inline constexpr std::size_t kMaxRecentFiles = 10;
// A larger recent.json is ignored unread (ten paths take a few kilobytes).
inline constexpr std::size_t kMaxRecentFilesBytes = 1u << 20;

// $XDG_CONFIG_HOME/skyeditor when XDG_CONFIG_HOME is an absolute path, else $HOME/.config/skyeditor;
// empty when neither is set (the editor then keeps no settings).
std::filesystem::path ConfigDirectory();

class RecentFiles {
 public:
  // Reads `file` (a JSON array of paths) with the guarded reader (presets/file_reader.h); a missing,
  // malformed, oversized or non-regular file (a FIFO, a link to /dev/zero) gives an empty list.
  explicit RecentFiles(std::filesystem::path file);

  const std::vector<std::string>& paths() const { return paths_; }
  // Moves `path` (made absolute) to the front, keeps at most kMaxRecentFiles, and writes the file
  // atomically. Returns an error message when the file cannot be written (the list still changes).
  // A path that is not UTF-8 is kept in the list but not written to the file. Never throws.
  std::string Add(const std::string& path);

 private:
  std::filesystem::path file_;
  std::vector<std::string> paths_;
};

// The inspector's open sections ("sun", "camera"), remembered across runs in inspector.json in the
// settings folder: a JSON object {"open_sections": [...]} read with the guarded reader (a missing or
// malformed file gives nullopt: the defaults) and written atomically. Unknown names are dropped.
std::optional<std::set<std::string>> ReadOpenSections(const std::filesystem::path& file);
std::string WriteOpenSections(const std::filesystem::path& file, const std::set<std::string>& sections);

}  // namespace sky::app
