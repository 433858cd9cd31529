// Every file hwsim writes goes through an OutputFile. A regular file (or a
// new one) is written to a temporary and renamed over it at the commit, so a
// failure or an interrupt leaves the old file, never half a new one; a
// symbolic link is followed and its target written, so the link stays. A
// character device or a FIFO (/dev/null, a pipe) is written in place: it is
// not replaced by a file. A folder, a block device or a socket is refused.
// Folders the path needs are made only at the commit, so a failure leaves
// none; until then the temporary waits in the nearest folder above that
// exists. Several outputs commit as a set: all renamed, or none.
#pragma once

#include "host/io/cleanup.hpp"
#include "host/io/file_error.hpp"

#include <cstdio>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

namespace hwsim::host::io {

/// An output that cannot be written: "OPTION PATH: problem" (or "problem"
/// alone for an output no option names).
class OutputError : public FileError {
public:
  using FileError::FileError;
};

class OutputFile {
public:
  /// Checks `path` (given by `option`, which opens every message; empty for
  /// none) and opens where its bytes go, so that a path that cannot be
  /// written fails now, before any work: the temporary, or the device or
  /// FIFO itself (a FIFO must have a reader). Throws OutputError.
  OutputFile(std::string option, std::string path);
  /// Uncommitted: the temporary is removed (a device is left as it is).
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// The open stream the bytes go to (closed by finish()).
  std::FILE* stream();
  /// Writes `text` to the stream; a failure is reported by finish().
  void write(std::string_view text);
  /// Closes the stream so that a writer that opens files itself (the EXR
  /// writer) can write `write_path()`; its errors are its own to report.
  void release_stream();
  /// Where the bytes go: the temporary, or the device in place.
  const std::string& write_path() const { return write_path_; }
  /// Flushes and closes the stream, if open; throws OutputError with the
  /// reason if any write failed (the temporary stays for the commit to
  /// remove or rename).
  void finish();

  const std::string& option() const { return option_; }
  const std::string& path() const { return path_; }     ///< as given
  const std::string& target() const { return target_; } ///< after symbolic links
  bool in_place() const { return in_place_; }
  bool committed() const { return committed_; }

  /// An OutputError naming this output: "OPTION PATH: problem".
  OutputError error(const std::string& problem) const;

private:
  friend void commit(std::span<OutputFile* const> given);
  void open_temporary();
  void open_in_place();
  void discard() noexcept;

  std::string option_, path_, target_, write_path_;
  bool in_place_ = false, committed_ = false, failed_ = false;
  int error_ = 0; ///< errno of the first failed write
  std::FILE* stream_ = nullptr;
  std::vector<std::string> folders_; ///< folders to make at the commit, outermost first
  Cleanup temporary_;
};

/// Commits `given` (each finished; those committed before are skipped) together: the folders they need made,
/// every temporary renamed over its target. If a step fails, what was done
/// is undone — the old files back, the new folders gone — and OutputError
/// names the file; a signal meanwhile waits until it is over.
void commit(std::span<OutputFile* const> given);
inline void commit(std::initializer_list<OutputFile*> files) {
  commit(std::span<OutputFile* const>(files.begin(), files.size()));
}
inline void commit(OutputFile& file) { commit({&file}); }

/// Writes `text` to `path` as an OutputFile and commits it.
void write_output(const std::string& option, const std::string& path, std::string_view text);

} // namespace hwsim::host::io
