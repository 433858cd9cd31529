// What a test of blocks by hand needs of a netlist: nets the test itself
// drives, and a write that lets the netlist settle.
#pragma once

#include "hwsim/core/simulator.hpp"

#include <cstdint>
#include <string>
#include <utility>

namespace hwsim::testing {

/// A testbench-driven net: the test is its one driver.
struct Input : Signal {
  Input(Module& m, std::string name, Format f, std::uint64_t init = 0) : Signal(m, std::move(name), f, init) {
    set_external();
  }
};

inline long long raw(const Signal& s) { return static_cast<long long>(s.raw()); }

/// Writes a raw value (keeping the low bits) and lets the netlist settle.
inline void drive(Simulator& sim, Signal& s, long long raw_value) {
  s.write_raw(raw_value);
  sim.settle();
}

} // namespace hwsim::testing
