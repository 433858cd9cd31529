// Output files: where a path leads, the temporary or the device it is
// written to, and the commit that renames a set into place or none of it.
#include "host/io/output.hpp"

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <sys/stat.h>
#include <unistd.h>

namespace hwsim::host::io {

namespace {

std::string why(int e) { return std::strerror(e != 0 ? e : EIO); }

std::string parent_of(const std::string& p) {
  const std::string parent = std::filesystem::path(p).parent_path().string();
  return parent.empty() ? "." : parent;
}

bool is_folder(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

// A descriptor the process holds (/dev/stdout, /dev/fd/3, /proc/self/fd/1)
// is written in place, whatever it leads to: a file renamed over its target
// would not be the one the descriptor writes.
bool is_descriptor(const std::string& p) {
  return p.rfind("/proc/", 0) == 0 || p.rfind("/dev/fd/", 0) == 0 || p == "/dev/stdout" || p == "/dev/stderr";
}

std::string unique_suffix() {
  static std::atomic<unsigned> counter{0};
  return std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

} // namespace

OutputError OutputFile::error(const std::string& problem) const {
  return OutputError(option_.empty() ? problem : option_ + " " + path_ + ": " + problem);
}

OutputFile::OutputFile(std::string option, std::string path) : option_(std::move(option)), path_(std::move(path)) {
  if (path_.empty()) throw error("no file name given");
  if (path_.back() == '/') throw error("names a folder (it ends in /); give the file's name");
  std::string p = path_;
  bool descriptor = false;
  for (int hops = 0;; ++hops) {
    descriptor = descriptor || is_descriptor(p);
    struct stat ls {};
    if (::lstat(p.c_str(), &ls) != 0) {
      const int e = errno;
      if (e == ENOENT) break; // a new file
      if (e == ENOTDIR) {
        // Some folder on the way is a file: name it.
        for (std::string up = parent_of(p); up != "." && up != "/"; up = parent_of(up)) {
          struct stat st {};
          if (::stat(up.c_str(), &st) == 0 && !S_ISDIR(st.st_mode)) throw error(up + " is not a folder");
        }
      }
      throw error("cannot write " + p + ": " + why(e));
    }
    if (S_ISLNK(ls.st_mode)) {
      if (hops >= 40) throw error("cannot write " + path_ + ": " + why(ELOOP));
      struct stat st {};
      if (::stat(p.c_str(), &st) == 0 && (descriptor || !S_ISREG(st.st_mode))) {
        ls = st; // what the link leads to decides
        p = path_;
      } else {
        char text[PATH_MAX];
        const ssize_t n = ::readlink(p.c_str(), text, sizeof text - 1);
        if (n < 0) throw error("cannot write " + p + ": " + why(errno));
        const std::string to(text, static_cast<std::size_t>(n));
        p = to[0] == '/' ? to : (std::filesystem::path(parent_of(p)) / to).string();
        continue;
      }
    }
    if (S_ISDIR(ls.st_mode)) throw error("is a directory");
    if (S_ISREG(ls.st_mode) && !descriptor) break; // replaced through a temporary
    if (S_ISREG(ls.st_mode) || S_ISCHR(ls.st_mode) || S_ISFIFO(ls.st_mode)) {
      target_ = p;
      open_in_place();
      return;
    }
    throw error(std::string("is a ") + (S_ISBLK(ls.st_mode) ? "block device" : "socket") +
                ": hwsim writes files, character devices (/dev/null) and FIFOs, not that");
  }
  target_ = p;
  // The folders to make, and the nearest one above that exists, where the
  // temporary waits until the commit makes them.
  std::string dir = parent_of(target_);
  for (; !is_folder(dir); dir = parent_of(dir)) {
    struct stat ls {};
    if (::lstat(dir.c_str(), &ls) == 0) throw error(dir + " is not a folder");
    folders_.insert(folders_.begin(), dir);
    if (dir == "." || dir == "/") break;
  }
  std::string base = std::filesystem::path(target_).filename().string();
  if (base.size() > 128) base.resize(128);
  write_path_ = (std::filesystem::path(dir) /
                 (base + ".tmp-" + unique_suffix() + std::filesystem::path(target_).extension().string()))
                    .string();
  open_temporary();
}

void OutputFile::open_temporary() {
  temporary_ = Cleanup(write_path_); // armed before the file exists: a signal now removes it too
  const int fd = ::open(write_path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) {
    const int e = errno;
    temporary_.release();
    if (!folders_.empty()) throw error("cannot make the folder " + parent_of(target_) + ": " + why(e));
    throw error("cannot write " + path_ + ": " + why(e));
  }
  stream_ = ::fdopen(fd, "wb");
  if (!stream_) {
    const int e = errno;
    ::close(fd);
    discard();
    throw error("cannot write " + path_ + ": " + why(e));
  }
}

void OutputFile::open_in_place() {
  in_place_ = true;
  write_path_ = path_;
  // O_NONBLOCK: a FIFO nobody reads fails at once (ENXIO) rather than wait.
  const int fd = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_NOCTTY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    const int e = errno;
    throw error("cannot write " + path_ + ": " + (e == ENXIO ? "a FIFO with no reader" : why(e)));
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  stream_ = ::fdopen(fd, "wb");
  if (!stream_) {
    const int e = errno;
    ::close(fd);
    throw error("cannot write " + path_ + ": " + why(e));
  }
}

OutputFile::~OutputFile() {
  if (!committed_) discard();
  else if (stream_) std::fclose(stream_);
}

void OutputFile::discard() noexcept {
  if (stream_) std::fclose(stream_);
  stream_ = nullptr;
  if (temporary_.armed()) {
    ::unlink(write_path_.c_str());
    temporary_.release();
  }
}

std::FILE* OutputFile::stream() {
  if (!stream_) throw std::logic_error("OutputFile::stream after the stream was closed");
  return stream_;
}

void OutputFile::write(std::string_view text) {
  if (failed_ || text.empty()) return;
  if (std::fwrite(text.data(), 1, text.size(), stream()) != text.size()) {
    failed_ = true;
    error_ = errno;
  }
}

void OutputFile::release_stream() {
  if (!stream_) return;
  finish();
}

void OutputFile::finish() {
  if (stream_) {
    errno = 0;
    if ((std::fflush(stream_) != 0 || std::ferror(stream_)) && !failed_) {
      failed_ = true;
      error_ = errno;
    }
    errno = 0;
    if (std::fclose(stream_) != 0 && !failed_) {
      failed_ = true;
      error_ = errno;
    }
    stream_ = nullptr;
  }
  if (failed_) throw error("cannot write " + path_ + ": " + why(error_));
}

void commit(std::span<OutputFile* const> given) {
  const HoldSignals hold; // an interrupt waits: the old set or the new one
  std::vector<OutputFile*> files;
  for (OutputFile* f : given)
    if (f != nullptr && !f->committed_) files.push_back(f);
  for (OutputFile* f : files) f->finish();
  std::vector<std::string> made;
  const auto unmake = [&] {
    for (auto it = made.rbegin(); it != made.rend(); ++it) ::rmdir(it->c_str());
  };
  for (OutputFile* f : files)
    for (const std::string& dir : f->folders_) {
      if (::mkdir(dir.c_str(), 0777) == 0) {
        made.push_back(dir);
      } else if (!(errno == EEXIST && is_folder(dir))) {
        const int e = errno;
        unmake();
        throw f->error("cannot make the folder " + dir + ": " + why(e));
      }
    }
  // With more than one file, each old one is kept under another name until
  // every new one is in place, to be put back if a rename fails.
  struct Step {
    std::string backup;  ///< the old file's other name; empty: none
    bool linked = false; ///< backup is a second link (the old name still holds it)
    bool renamed = false;
  };
  std::vector<Step> steps(files.size());
  const bool set = files.size() > 1;
  const auto restore = [&](std::size_t upto) {
    for (std::size_t j = 0; j < upto; ++j) {
      OutputFile& f = *files[j];
      Step& s = steps[j];
      if (f.in_place_) continue;
      if (!s.backup.empty() && (s.renamed || !s.linked)) ::rename(s.backup.c_str(), f.target_.c_str());
      else if (!s.backup.empty()) ::unlink(s.backup.c_str());
      else if (s.renamed) ::unlink(f.target_.c_str());
    }
    unmake();
  };
  for (std::size_t i = 0; i < files.size() && set; ++i) {
    OutputFile& f = *files[i];
    struct stat st {};
    if (f.in_place_ || ::lstat(f.target_.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;
    Step& s = steps[i];
    s.backup = f.target_ + ".old-" + unique_suffix();
    if (::link(f.target_.c_str(), s.backup.c_str()) == 0) s.linked = true;
    else if (::rename(f.target_.c_str(), s.backup.c_str()) != 0) s.backup.clear();
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    OutputFile& f = *files[i];
    if (f.in_place_) continue;
    if (::rename(f.write_path_.c_str(), f.target_.c_str()) != 0) {
      const int e = errno;
      restore(i + 1);
      throw f.error("cannot write " + f.target_ + ": " + why(e));
    }
    steps[i].renamed = true;
    f.temporary_.release();
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (!steps[i].backup.empty()) ::unlink(steps[i].backup.c_str());
    files[i]->committed_ = true;
  }
}

void write_output(const std::string& option, const std::string& path, std::string_view text) {
  OutputFile f(option, path);
  f.write(text);
  commit(f);
}

} // namespace hwsim::host::io
