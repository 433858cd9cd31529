// The compiled schedule's library: the C++ the simulator wrote for a netlist
// (Emitter), built by the system's C++ compiler into a shared library and
// loaded. Built libraries are kept in a cache directory under a hash of
// their source, so a netlist is compiled once per machine, not once per run.
//
//   HWSIM_CXX        the compiler (default: the one hwsim was built with)
//   HWSIM_CACHE_DIR  the cache (default: $XDG_CACHE_HOME/hwsim, or
//                    ~/.cache/hwsim, or the temporary directory's hwsim/)
#pragma once

#include <cstdint>
#include <string>

namespace hwsim::compiled {

/// The functions of a compiled netlist: the words, and its pointers.
using Fn = void (*)(std::uint64_t* w, void* const* ctx);

struct Library {
  Fn inputs = nullptr;   ///< after the host's writes: their static readers, in order
  Fn edge = nullptr;     ///< a rising edge: the clocked processes, then their static readers
  std::string path;      ///< the shared library
  bool built = false;    ///< compiled now (false: found in the cache or loaded already)
};

/// The prelude every compiled netlist starts with: its types and helpers.
const char* prelude();

/// Builds (or finds) and loads the library of `source`, a whole translation
/// unit defining hwsim_edge and hwsim_inputs extern "C". Throws std::runtime_error
/// naming the compiler and its first error if it cannot.
Library load(const std::string& source);

/// The compiler and cache directory load() uses.
std::string compiler();
std::string cache_dir();

} // namespace hwsim::compiled
