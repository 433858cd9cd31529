// The wrapper synthesis puts around a netlist's top module: a register on
// every input and output, so the clock nextpnr reports runs register to
// register, with the top kept a module of its own (keep_hierarchy) so its
// cells are counted apart from the wrapper's.
#pragma once

#include <string>
#include <vector>

namespace hwsim::hardware {

/// A port of the top module as Yosys elaborated it.
struct Port {
  enum class Dir { in, out, inout };
  std::string name;
  Dir dir = Dir::in;
  int width = 1;
};

/// The ports of the one module in `rtlil` (Yosys's `dump` of it), in their
/// declared order.
std::vector<Port> rtlil_ports(const std::string& rtlil);

/// How the wrapper reaches the top's ports.
enum class Pads {
  pins,   ///< every input and output bit a pin of its own, through a register
  serial, ///< the clock and two pins: the input registers one shift chain fed
          ///< by a pin, the output registers captured and shifted out to a pin
};

struct Wrapper {
  static constexpr const char* module = "hwsim_synth_top";
  static constexpr const char* instance = "hwsim_dut"; ///< the top's instance in it
  std::string verilog;
  std::string clock;  ///< its clock port: the top's, or hwsim_clk if the top has none
  long registers = 0; ///< flip-flops it adds
  long luts = 0;      ///< two-input gates it adds (serial: the output chain's XORs)
  long pins = 0;      ///< pins it needs, the clock's included
};

/// The input and output bits of `ports`, the clock port `clock` not counted.
long data_bits(const std::vector<Port>& ports, const std::string& clock, Port::Dir dir);

/// The wrapper of module `top` with `ports` (inputs and outputs only); the
/// top's input `clock` (empty: none) is driven by the wrapper's clock.
Wrapper make_wrapper(const std::string& top, const std::vector<Port>& ports, const std::string& clock, Pads pads);

/// `name` as a Verilog identifier: as it is when it is a simple one, else
/// escaped (`\name `).
std::string verilog_ident(const std::string& name);

} // namespace hwsim::hardware
