// The Verilog back end: one walk over an elaborated netlist's modules and
// cells. A module with a cell becomes an instance of the primitive
// library's module for its kind (blocks/primitives/verilog/), the cell's
// constants its parameters (hwsim/verilog/kinds.cpp holds the one table
// from kinds and fields to modules and parameters); a module without one (a
// figure's device, a sub-figure inside Fig. 4.10) becomes a Verilog module
// of its own, with the hwsim instance names, so that the netlist reads like
// the figure and like hwsim's VCD. Nets that cross a device's boundary
// become its ports; the words a host drives become the top's inputs.
#pragma once

#include "hwsim/core/embedded.hpp"
#include "hwsim/core/module.hpp"

#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace hwsim::verilog {

/// A netlist the writer cannot express (a cell of a kind without a module,
/// a signal no cell drives that a cell outside reads): names the place.
class ExportError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Where one hwsim signal's word is in the exported design: variable `var`
/// of Verilog scope `scope` ("fig3_3.PSm", "q"), bits lsb … lsb+width−1.
struct Probe {
  const Signal* signal = nullptr;
  std::string scope, var;
  int lsb = 0, width = 1;
};

/// An input of the top module and the hwsim signal that feeds it.
struct TopInput {
  const Signal* signal = nullptr;
  std::string name;
  int width = 1;
  bool clock = false; ///< the clock pin: the harness toggles it, never loads it
};

struct File {
  std::string name; ///< a file name, no folder
  std::string text;
};

struct Design {
  std::string top;                     ///< the top module's name
  std::vector<File> files;             ///< the modules (NAME.v, library ones too) and the memory images (.hex)
  std::vector<std::string> modules;    ///< the .v files, the top's last
  std::vector<TopInput> inputs;        ///< the top's inputs in port order
  std::vector<Probe> probes;           ///< every signal the export carries, in the simulator's order
  std::vector<const Signal*> unprobed; ///< signals with no word in the export (a cell's inner state, unread pins)
};

struct Options {
  /// The primitive library's modules by file name ("adder.v").
  std::span<const EmbeddedFile> library;
  /// A kind whose instances get a wrong parameter (the adder's sum one bit
  /// narrower): how a test shows co-simulation finds a broken export.
  std::string fault;
};

/// Writes `top` (elaborated, the top of its simulator) as Verilog-2005.
/// Throws ExportError.
Design write(const Module& top, const Options& options);

/// A hwsim name as a Verilog identifier (letters, digits and single
/// underscores; not a keyword of Verilog or SystemVerilog).
std::string identifier(const std::string& name);

} // namespace hwsim::verilog
