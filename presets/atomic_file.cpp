// POSIX implementation of the atomic write: mkstemp in the target's folder, write, fsync, close,
// rename over the target, fsync the folder. Any failure unlinks the temporary file.
#include "presets/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <system_error>
#include <vector>

namespace sky::presets {
namespace {

namespace fs = std::filesystem;

// Room left for ".NAME.tmp-XXXXXX" within NAME_MAX (255) when NAME is long.
constexpr std::size_t kMaxTempStem = 200;

// umask(2) can only be read by setting it, which races with other threads; Linux reports it here.
mode_t CurrentUmask() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("Umask:", 0) == 0) return static_cast<mode_t>(std::stoul(line.substr(6), nullptr, 8));
  }
  return 022;
}

}  // namespace

std::string ErrnoText(int error) { return std::error_code(error, std::generic_category()).message(); }

WriteResult WriteFileAtomically(const fs::path& requested, std::string_view bytes) {
  const auto failure = [&](const std::string& what, int error) {
    return WriteResult{requested.string() + ": " + what + ": " + ErrnoText(error)};
  };

  // Replace what a symbolic link points to, not the link.
  // Follow the chain by hand: the last target may not exist yet (a dangling link is created).
  fs::path path = requested;
  std::error_code ec;
  for (int hops = 0; fs::is_symlink(path, ec); ++hops) {
    if (hops == 40) return failure("cannot resolve the symbolic link", ELOOP);
    const fs::path target = fs::read_symlink(path, ec);
    if (ec) return failure("cannot resolve the symbolic link", ec.value());
    path = target.is_absolute() ? target : path.parent_path() / target;
  }
  fs::path folder = path.parent_path();
  if (folder.empty()) folder = ".";

  struct stat target;
  mode_t mode = 0;
  bool target_exists = false;
  if (stat(path.c_str(), &target) == 0) {
    target_exists = true;
    if (!S_ISREG(target.st_mode))
      return failure("not a regular file", S_ISDIR(target.st_mode) ? EISDIR : EINVAL);
    mode = target.st_mode & 07777;
  } else if (errno == ENOENT) {
    mode = 0666 & ~CurrentUmask();
  } else {
    return failure("cannot inspect the file", errno);
  }

  std::string leaf = ".";  // built step by step: "." + string trips GCC 12's -Wrestrict at -O3
  leaf += path.filename().string().substr(0, kMaxTempStem);
  leaf += ".tmp-XXXXXX";
  const std::string pattern = (folder / leaf).string();
  std::vector<char> temp_name(pattern.begin(), pattern.end());
  temp_name.push_back('\0');
  int fd = mkostemp(temp_name.data(), O_CLOEXEC);
  if (fd < 0) return failure("cannot create a temporary file in " + folder.string(), errno);

  const auto abandon = [&](const std::string& what) {
    const int error = errno;
    if (fd >= 0) close(fd);
    unlink(temp_name.data());
    return failure(what, error);
  };

  if (fchmod(fd, mode) != 0) return abandon("cannot set the permissions of the temporary file");
  // Keep the owner and group of a replaced file where allowed (best effort: only root may give a
  // file away, and a group change needs membership).
  if (target_exists && fchown(fd, target.st_uid, target.st_gid) != 0) errno = 0;
  const char* data = bytes.data();
  std::size_t remaining = bytes.size();
  while (remaining > 0) {
    const ssize_t written = write(fd, data, remaining);
    if (written < 0) {
      if (errno == EINTR) continue;
      return abandon("cannot write the temporary file " + std::string(temp_name.data()));
    }
    data += written;
    remaining -= static_cast<std::size_t>(written);
  }
  if (fsync(fd) != 0) return abandon("cannot flush the temporary file to disk");
  const int closed = close(fd);
  fd = -1;
  if (closed != 0) return abandon("cannot close the temporary file");
  if (rename(temp_name.data(), path.c_str()) != 0) return abandon("cannot rename the temporary file over it");

  // Make the rename itself durable; the file is already complete, so a failure here is not reported.
  const int folder_fd = open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (folder_fd >= 0) {
    fsync(folder_fd);
    close(folder_fd);
  }
  return {};
}

}  // namespace sky::presets
