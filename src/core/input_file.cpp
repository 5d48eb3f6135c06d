// ReadInputFile: open once (O_NONBLOCK), fstat the descriptor, read at most the limit.
#include "scole/core/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <algorithm>
#include <cstring>

#include "scole/core/error.hpp"

namespace scole {
namespace {

/// Closes the descriptor it holds.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

const char* KindOf(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string Limit(std::size_t max_bytes) {
  return "a regular file of at most " + std::to_string(max_bytes) + " bytes";
}

}  // namespace

std::string ReadInputFile(const std::string& path, std::size_t max_bytes) {
  // O_NONBLOCK: opening a FIFO for reading returns at once instead of waiting for a writer
  // (and a signal then ends the program as documented); it does not change a regular file.
  const Descriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0)
    throw InputError({path, 0, 0}, "", "cannot open file", std::strerror(errno), "an existing, readable file");
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0)
    throw InputError({path, 0, 0}, "", "cannot open file", std::strerror(errno), "an existing, readable file");
  if (S_ISDIR(st.st_mode)) throw InputError({path, 0, 0}, "", "is a directory, not a file", "", Limit(max_bytes));
  if (!S_ISREG(st.st_mode))
    throw InputError({path, 0, 0}, "", "not a regular file", KindOf(st.st_mode), Limit(max_bytes));
  if (st.st_size < 0 || static_cast<unsigned long long>(st.st_size) > max_bytes)
    throw InputError({path, 0, 0}, "", "the file is too large", std::to_string(st.st_size) + " bytes",
                     Limit(max_bytes));
  // Read up to one byte past the limit: a file whose stated size is wrong (procfs says 0) or
  // that grows meanwhile is refused, never read without bound.
  std::string text(static_cast<std::size_t>(st.st_size) + 1, '\0');
  std::size_t used = 0;
  for (;;) {
    if (used == text.size()) {
      if (text.size() > max_bytes)
        throw InputError({path, 0, 0}, "", "the file is too large", "more than " + std::to_string(max_bytes) + " bytes",
                         Limit(max_bytes));
      text.resize(std::min(max_bytes + 1, 2 * text.size() + 4096));
    }
    const ssize_t n = ::read(fd.get(), text.data() + used, text.size() - used);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError({path, 0, 0}, "", "cannot read file", std::strerror(errno), "a readable file");
    if (n == 0) break;
    used += static_cast<std::size_t>(n);
  }
  text.resize(used);
  return text;
}

}  // namespace scole
