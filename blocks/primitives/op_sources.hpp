// Where the primitives' ops are built into the binary (scripts/embed.cmake):
// what a primitive hands its cell, so that the compiled schedule's C++
// includes the very header its interpreted process calls.
#pragma once

#include "hwsim/core/embedded.hpp"

#include <span>

namespace hwsim::blocks {

std::span<const EmbeddedFile> op_sources();

} // namespace hwsim::blocks
