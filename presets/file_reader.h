// The one guarded reader of input files (presets, editor scripts, the recent-files list): regular
// files only, opened without blocking and read up to a size cap, so a FIFO, a device or a huge file
// is an error naming the path instead of a hang or unbounded memory.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace sky::presets {

struct ReadResult {
  std::string text;
  std::string error;  // empty on success; otherwise names the path and the reason
  bool Ok() const { return error.empty(); }
};

// Reads `path` whole. Fails, naming the path, when it cannot be opened, is not a regular file (a
// directory, a FIFO, a device, also through a symbolic link), or holds more than `max_bytes` bytes;
// `what` names the expected content in that message ("a preset"). Only regular files are ever read,
// so no read can block on a device or a pipe; the cap also holds for a file that grows while read.
ReadResult ReadRegularFile(const std::filesystem::path& path, std::size_t max_bytes, std::string_view what);

}  // namespace sky::presets
