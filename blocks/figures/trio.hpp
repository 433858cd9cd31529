// Three identical primitives for the x, y, z components of a vector, under
// one instance label: Trio<Register> Rg2 gives Rg2.x, Rg2.y, Rg2.z in the
// VCD and the cost table, so a figure's vector block keeps its one label.
#pragma once

#include "hwsim/core/module.hpp"

#include <cstddef>
#include <string>

namespace hwsim::figures {

template <class Block> class Trio final : public Module {
public:
  /// Each component is built with the same arguments after its parent and name.
  template <class... Args> Trio(Module& parent, std::string name, const Args&... args)
      : Module(parent, std::move(name)), x(*this, "x", args...), y(*this, "y", args...), z(*this, "z", args...) {}

  Block& operator[](std::size_t i) { return i == 0 ? x : i == 1 ? y : z; }
  const Block& operator[](std::size_t i) const { return i == 0 ? x : i == 1 ? y : z; }

  Block x, y, z;
};

} // namespace hwsim::figures
