// The compiled schedule's library: the C++ the simulator wrote for a netlist
// (Emitter), built by the system's C++ compiler into a shared library and
// loaded. Built libraries are kept in a cache directory under a hash of
// their source, so a netlist is compiled once per machine, not once per run.
//
//   HWSIM_CXX        the compiler (default: the one hwsim was built with)
//   HWSIM_CACHE_DIR  the cache (default: $XDG_CACHE_HOME/hwsim, or
//                    ~/.cache/hwsim, or the temporary directory's hwsim/)
#pragma once

#include "hwsim/core/embedded.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace hwsim::compiled {

/// The functions of a compiled netlist: the words, and its pointers.
using Fn = void (*)(std::uint64_t* w, void* const* ctx);

/// After the host's writes: commits the hosted inputs (each from the word
/// waiting for it, Signal's next_), then, if one changed or `force`, runs the
/// static processes the inputs reach, in order.
using InputsFn = void (*)(std::uint64_t* w, void* const* ctx, int force);

struct Library {
  InputsFn inputs = nullptr; ///< the host's inputs: hwsim_inputs
  Fn edge = nullptr;         ///< a rising edge: the clocked processes, then their static readers
  /// A falling edge and the rising edge after it: the inputs' function
  /// (without force) if the host wrote an input (the int, here), then the
  /// clock's word 1 and the edge's function.
  InputsFn cycle = nullptr;
  std::string path;   ///< the shared library
  bool built = false; ///< compiled now (false: found in the cache or loaded already)
};

/// The prelude every compiled netlist starts with: its types.
const char* prelude();

/// The kernel's headers the compiled C++ includes (hwsim/fixed/), built
/// into the binary (scripts/embed.cmake), by path.
std::span<const EmbeddedFile> kernel_sources();

/// Builds (or finds) and loads the library of `source`, a whole translation
/// unit defining hwsim_edge, hwsim_inputs and hwsim_cycle extern "C". Throws std::runtime_error
/// naming the compiler and its first error if it cannot.
/// `flags`: the compiler's further flags (after the schedule's own).
Library load(const std::string& source, const std::vector<std::string>& flags = {});

/// The compiler and cache directory load() uses.
std::string compiler();
std::string cache_dir();

} // namespace hwsim::compiled
