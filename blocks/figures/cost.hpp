// Hardware cost of a netlist, counted from its instances (not hand-kept
// tables): multipliers, adders, registers and their bits, multiplexers,
// comparators, PROM words × bits.
#pragma once

#include "hwsim/core/module.hpp"

#include <string>
#include <vector>

namespace hwsim::figures {

struct Component {
  std::string path;     ///< instance path, e.g. "fig3_3.MUL"
  std::string kind;     ///< multiplier, adder, accumulator, register, counter, mux, comparator, prom, key
  std::string detail;   ///< widths, e.g. "24×18 → 24"
  std::size_t bits = 0; ///< stored bits (registers, PROMs)
};

struct Cost {
  std::vector<Component> parts;
  int multipliers = 0;
  int adders = 0;    ///< two-operand adders (an accumulator counts one, an n-operand adder n−1)
  int registers = 0; ///< registers, including accumulators' and counters'
  std::size_t register_bits = 0;
  int muxes = 0;
  int comparators = 0;
  std::size_t prom_bits = 0;
  std::size_t ram_bits = 0; ///< line buffers (fig4_10)
};

Cost cost_of(const Module& top);

} // namespace hwsim::figures
