// Atomic file replacement: write a temporary file beside the target, flush it to disk, rename it
// over the target. Readers see the old bytes or the new ones, never a mix; failures leave the old file.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace sky::presets {

struct WriteResult {
  std::string error;  // empty on success; otherwise names the path and the reason (strerror)
  bool Ok() const { return error.empty(); }
};

// Replaces `path` with `bytes`. An existing target keeps its permission bits (a new one gets
// 0666 minus the umask); a symbolic link is followed and its target replaced. On any failure the
// temporary file is removed and the old file, if any, stays byte-identical.
WriteResult WriteFileAtomically(const std::filesystem::path& path, std::string_view bytes);

// An errno value as text ("Permission denied"), for messages that name a path and a reason.
std::string ErrnoText(int error);

}  // namespace sky::presets
