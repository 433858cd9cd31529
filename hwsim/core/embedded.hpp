// A text built into the binary at build time (scripts/embed.cmake): the
// microprograms, and the headers the compiled schedule's C++ includes.
#pragma once

namespace hwsim {

struct EmbeddedFile {
  const char* path; ///< from the repository's root, or the file's stem
  const char* text;
};

} // namespace hwsim
