// The guarded reader (presets/file_reader.h): open with O_NONBLOCK, fstat, refuse all but regular
// files, read at most the cap plus one byte.
#include "presets/file_reader.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>

#include "presets/atomic_file.h"

namespace sky::presets {

ReadResult ReadRegularFile(const std::filesystem::path& path, std::size_t max_bytes, std::string_view what) {
  const auto failure = [&](const std::string& message) { return ReadResult{{}, message}; };
  const auto too_large = [&] {
    return failure(path.string() + " is larger than " + std::to_string(max_bytes) + " bytes; it is not " +
                   std::string(what));
  };
  // O_NONBLOCK: opening a FIFO without a writer must not hang; it is refused below.
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) return failure("cannot open " + path.string() + ": " + ErrnoText(errno));
  struct stat info {};
  if (fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    const bool directory = S_ISDIR(info.st_mode);
    close(fd);
    return failure("cannot read " + path.string() + ": " +
                   (directory ? ErrnoText(EISDIR)
                              : "not a regular file (" + std::string(what) + " is read from a file)"));
  }
  if (static_cast<std::uintmax_t>(info.st_size) > max_bytes) {
    close(fd);
    return too_large();
  }
  std::string text;
  text.reserve(static_cast<std::size_t>(info.st_size));
  char buffer[1 << 16];
  for (;;) {
    const ssize_t got = read(fd, buffer, sizeof buffer);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) {
      const int error = errno;
      close(fd);
      return failure("cannot read " + path.string() + ": " + ErrnoText(error));
    }
    if (got == 0) break;
    text.append(buffer, static_cast<std::size_t>(got));
    if (text.size() > max_bytes) {
      close(fd);
      return too_large();
    }
  }
  close(fd);
  return {std::move(text), {}};
}

}  // namespace sky::presets
