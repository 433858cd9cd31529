// Lock-step co-simulation of a schematic's export under Verilator (or
// Icarus Verilog) against hwsim: the same words on the top's inputs before
// and after every rising edge, every signal the export carries compared
// after every clock.
#pragma once

#include "host/hardware/export.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace hwsim::hardware {

enum class Simulator : std::uint8_t {
  verilator, ///< built with --vpi, driven over pipes a chunk of clocks at a time
  icarus,    ///< iverilog -g2005 and vvp: a testbench reads every clock's inputs, writes every probe
};

struct CosimRequest {
  Simulator simulator = Simulator::verilator;
  std::uint64_t clocks = 10000;
  std::uint64_t seed = 1;
  std::size_t inputs = 256;      ///< distinct sweep inputs, cycled through
  std::filesystem::path work;    ///< the build folder; empty: a fresh one under $TMPDIR, removed after
  double build_timeout_s = 1800; ///< the simulator's build (and Icarus's run)
};

struct Divergence {
  std::string signal;  ///< hwsim's path ("fig3_3.PSm.q")
  std::string verilog; ///< the export's scope.variable[bits]
  std::uint64_t clock = 0;
  std::uint64_t hwsim = 0, rtl = 0;
  int width = 1;
};

struct CosimResult {
  std::uint64_t clocks = 0;       ///< clocks compared
  std::size_t signals = 0;        ///< signals compared at each
  std::size_t inside_blocks = 0;  ///< hwsim signals with no word in the export (a block's inner state)
  std::uint64_t computations = 0; ///< computations started (an input loaded, start raised)
  std::optional<Divergence> first;
  double build_s = 0, run_s = 0;
  std::string simulator; ///< its version line
};

/// Builds `e`'s design with the simulator and runs it beside e.bench for
/// `r.clocks` clocks. Throws SynthToolError (synth.hpp) when the simulator
/// is missing or its build fails.
CosimResult cosim(Export& e, const CosimRequest& r);

/// The testbench that drives the design under Icarus (cosim_icarus.cpp):
/// reads `clocks` clocks of input words (before the edge, then after it)
/// from stimulus.hex and writes every probe's word after each clock to
/// probes.txt, one clock a line.
std::string icarus_testbench(const verilog::Design& d, std::uint64_t clocks);

/// The C++ that drives the Verilated model (written beside the design):
/// reads the inputs' words for a clock from standard input, writes every
/// probe's word to standard output.
std::string harness_source(const verilog::Design& d);

} // namespace hwsim::hardware
