// The error of an input or output file the user named: one line naming the
// file (and the option that gave it), exit status 2 like any usage error.
#pragma once

#include <stdexcept>
#include <string>

namespace hwsim::host::io {

class FileError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

} // namespace hwsim::host::io
