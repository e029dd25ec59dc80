// POSIX implementation of the atomic write: mkstemp in the target's folder, write, fsync, close,
// rename over the target, fsync the folder. Any failure unlinks the temporary file.
#include "presets/atomic_file.h"

#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <mutex>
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

// The temporary files being written, for the signal handler: fixed buffers and lock-free flags, so
// that the handler only reads memory and calls unlink(2), both async-signal-safe.
enum SlotState : int { kFree = 0, kFilling = 1, kArmed = 2 };
struct TempSlot {
  std::atomic<int> state{kFree};
  char path[PATH_MAX];
};
static_assert(std::atomic<int>::is_always_lock_free);
constexpr int kTempSlots = 16;
TempSlot g_temp_slots[kTempSlots];

constexpr int kCleanupSignals[] = {SIGTERM, SIGINT, SIGHUP, SIGQUIT};

// Removes every registered temporary file, then lets the signal do what it would have done: the
// handler is installed with SA_RESETHAND, so the signal raised again (blocked until the handler
// returns) takes the default action.
void RemoveTempFilesAndReraise(int signal_number) {
  const int saved_errno = errno;
  for (TempSlot& slot : g_temp_slots) {
    if (slot.state.load() == kArmed) unlink(slot.path);
  }
  raise(signal_number);
  errno = saved_errno;
}

// Installs the handler for the signals whose disposition is still the default: a program (or a
// parent, with SIG_IGN as nohup does) that chose its own handling keeps it.
void InstallCleanupHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (const int signal_number : kCleanupSignals) {
      struct sigaction old {};
      if (sigaction(signal_number, nullptr, &old) != 0 || old.sa_handler != SIG_DFL ||
          (old.sa_flags & SA_SIGINFO) != 0) {
        continue;
      }
      struct sigaction action {};
      action.sa_handler = RemoveTempFilesAndReraise;
      sigemptyset(&action.sa_mask);
      action.sa_flags = SA_RESETHAND;
      sigaction(signal_number, &action, nullptr);
    }
  });
}

}  // namespace

int RegisterTempFile(const char* path) {
  InstallCleanupHandlers();
  if (std::strlen(path) >= PATH_MAX) return -1;
  for (int i = 0; i < kTempSlots; ++i) {
    int expected = kFree;
    if (g_temp_slots[i].state.compare_exchange_strong(expected, kFilling)) {
      std::strcpy(g_temp_slots[i].path, path);
      g_temp_slots[i].state.store(kArmed);
      return i;
    }
  }
  return -1;  // more concurrent writes than slots: this one is not cleaned up on a signal
}

void UnregisterTempFile(int slot) {
  if (slot >= 0 && slot < kTempSlots) g_temp_slots[slot].state.store(kFree);
}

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
    // The rule of the kernel's fs.protected_symlinks, applied whatever the sysctl says: in a sticky,
    // world-writable folder (/tmp) follow a link only when it is ours or the folder owner's, so that
    // another user's planted link cannot aim our write at our own files.
    struct stat link {};
    struct stat parent {};
    fs::path link_folder = path.parent_path();
    if (link_folder.empty()) link_folder = ".";
    if (lstat(path.c_str(), &link) == 0 && stat(link_folder.c_str(), &parent) == 0 &&
        (parent.st_mode & S_ISVTX) != 0 && (parent.st_mode & S_IWOTH) != 0 && link.st_uid != geteuid() &&
        link.st_uid != parent.st_uid) {
      return WriteResult{requested.string() + ": refusing to follow the symbolic link " + path.string() +
                         ": it belongs to another user in a sticky world-writable folder (as the kernel's "
                         "protected_symlinks rule)"};
    }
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
    // A read-only file is not replaced: not writable for us (access(2)), or with no write bit at all
    // (which also stops root, who passes access()).
    if (access(path.c_str(), W_OK) != 0 || (mode & 0222) == 0) {
      return failure("the file is read-only and is not replaced (make it writable first)", EACCES);
    }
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
  // Registered for the signal handler as it is created: the cleanup signals are blocked from before
  // mkostemp until the name is registered, so no signal finds the file unregistered.
  InstallCleanupHandlers();
  int fd = -1;
  int slot = -1;
  {
    sigset_t block;
    sigset_t previous;
    sigemptyset(&block);
    for (const int signal_number : kCleanupSignals) sigaddset(&block, signal_number);
    pthread_sigmask(SIG_BLOCK, &block, &previous);
    fd = mkostemp(temp_name.data(), O_CLOEXEC);
    const int error = errno;
    if (fd >= 0) slot = RegisterTempFile(temp_name.data());
    pthread_sigmask(SIG_SETMASK, &previous, nullptr);
    errno = error;
  }
  if (fd < 0) return failure("cannot create a temporary file in " + folder.string(), errno);

  const auto abandon = [&](const std::string& what) {
    const int error = errno;
    if (fd >= 0) close(fd);
    unlink(temp_name.data());
    UnregisterTempFile(slot);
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
  UnregisterTempFile(slot);

  // Make the rename itself durable; the file is already complete, so a failure here is not reported.
  const int folder_fd = open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (folder_fd >= 0) {
    fsync(folder_fd);
    close(folder_fd);
  }
  return {};
}

}  // namespace sky::presets
