// Reading an input file the user names (a scene, an OBJ mesh, a
// microprogram, a bench summary): a regular file, at most so many bytes,
// read whole. A FIFO, a device or a folder is refused before it is read, so
// `/dev/zero` cannot fill the memory and a FIFO with no writer cannot hang
// the command; the limit is in the message.
#pragma once

#include "host/io/file_error.hpp"

#include <cstddef>
#include <string>

namespace hwsim::host::io {

/// The most each kind of input may hold (README, "Errors and what is left").
inline constexpr std::size_t kSceneLimit = std::size_t{1} << 20;        ///< a scene file: 1 MiB
inline constexpr std::size_t kObjLimit = std::size_t{32} << 20;         ///< an OBJ mesh: 32 MiB
inline constexpr std::size_t kMicroprogramLimit = std::size_t{1} << 20; ///< a microprogram: 1 MiB
inline constexpr std::size_t kSummaryLimit = std::size_t{16} << 20;     ///< a JSON summary: 16 MiB

/// An input that cannot be read; what() is "PATH: problem".
class InputFileError : public FileError {
public:
  InputFileError(const std::string& path, const std::string& problem)
      : FileError(path + ": " + problem), problem(problem) {}
  std::string problem; ///< the message without the path
};

/// The contents of the regular file `path`, if it holds at most `limit`
/// bytes; `kind` names what it is in the message ("scene file"). A problem
/// reads after the path or a name: "cannot be opened: REASON", "is a FIFO,
/// not a regular file", "is larger than 1 MiB, the limit for a scene file". Throws
/// InputFileError for a file that is missing, unreadable, not a regular
/// file, or larger than the limit.
std::string read_input(const std::string& path, std::size_t limit, const std::string& kind);

/// "1 MiB", "64 MiB", "512 bytes".
std::string size_text(std::size_t bytes);

} // namespace hwsim::host::io
