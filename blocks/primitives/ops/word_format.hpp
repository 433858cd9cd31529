// The one constant of an op that moves a word without computing on it (a
// register stores it, a key block gates it, a sink records it): the word's
// format, which only the netlist needs (its width).
#pragma once

#include "hwsim/fixed/format.hpp"

namespace hwsim::ops {

struct WordFormat {
  Format f; // the word's

  template <class V> constexpr void visit(V&& v) const { v("f", f); }
};

} // namespace hwsim::ops
