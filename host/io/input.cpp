// Bounded reads of the user's input files.
#include "host/io/input.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <string_view>
#include <sys/stat.h>
#include <unistd.h>

namespace hwsim::host::io {

namespace {

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

} // namespace

std::string size_text(std::size_t bytes) {
  if (bytes >= (std::size_t{1} << 20) && bytes % (std::size_t{1} << 20) == 0)
    return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= 1024 && bytes % 1024 == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

std::string read_input(const std::string& path, std::size_t limit, const std::string& kind) {
  // O_NONBLOCK: opening a FIFO for reading would wait for a writer; it is
  // refused by its type below, before any read.
  const Fd f{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC)};
  if (f.fd < 0) throw InputFileError(path, std::string("cannot be opened: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) throw InputFileError(path, std::string("cannot be read: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw InputFileError(path, "is " + kind_of(st.st_mode) + ", not a regular file");
  const auto too_big = [&] {
    const char* article = std::string_view("AEIOUaeiou").find(kind[0]) != std::string_view::npos ? "an " : "a ";
    return InputFileError(path, "is larger than " + size_text(limit) + ", the limit for " + article + kind);
  };
  if (static_cast<unsigned long long>(st.st_size) > limit) throw too_big();
  // Back to blocking reads; read to the end, the limit checked again (the
  // file may grow while it is read).
  ::fcntl(f.fd, F_SETFL, ::fcntl(f.fd, F_GETFL) & ~O_NONBLOCK);
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t got = 0;
  for (;;) {
    if (got == text.size()) {
      if (text.size() > limit) throw too_big();
      text.resize(std::min(limit + 1, std::max<std::size_t>(4096, text.size() * 2)));
    }
    const ssize_t n = ::read(f.fd, text.data() + got, text.size() - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputFileError(path, std::string("cannot be read: ") + std::strerror(errno));
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  if (got > limit) throw too_big();
  text.resize(got);
  return text;
}

} // namespace hwsim::host::io
