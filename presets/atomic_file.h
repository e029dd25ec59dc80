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
// 0666 minus the umask); a symbolic link is followed and its target replaced, except a link of
// another user in a sticky world-writable folder (the kernel's protected_symlinks rule), which is
// an error. A read-only target (not writable for us, or without any write bit) is an error too. On
// any failure the temporary file is removed and the old file, if any, stays byte-identical; so it
// is when SIGTERM, SIGINT, SIGHUP or SIGQUIT arrive during the write (left at their default action,
// those signals remove the temporary file and then end the program as they would have). Only
// SIGKILL or a crash can leave a ".NAME.tmp-XXXXXX" beside the target; the target is never damaged.
WriteResult WriteFileAtomically(const std::filesystem::path& path, std::string_view bytes);

// The registry behind that signal cleanup, public for tests: registers a temporary file to remove if
// a cleanup signal arrives (and installs the handlers for the signals still at their default action).
// Returns a slot for UnregisterTempFile, or -1 when all slots are taken.
int RegisterTempFile(const char* path);
void UnregisterTempFile(int slot);

// An errno value as text ("Permission denied"), for messages that name a path and a reason.
std::string ErrnoText(int error);

}  // namespace sky::presets
