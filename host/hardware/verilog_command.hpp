// `hwsim verilog`, `hwsim cosim` and `hwsim synth`: a catalogue schematic as
// Verilog, that Verilog against hwsim clock by clock, and its synthesis.
#pragma once

#include "host/hardware/synth.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace hwsim::hardware {
struct Export;
}

namespace hwsim::host {

/// The schematic and its parameters, as `hwsim run` takes them.
struct ExportOptions {
  std::string id;
  std::vector<std::string> params;
  int frac_bits = 0;
  std::string microcode;
};

struct VerilogOptions {
  ExportOptions e;
  std::string out; ///< empty: out/verilog/ID
  bool json = false;
};

struct CosimOptions {
  ExportOptions e;
  std::uint64_t clocks = 10000;
  std::uint64_t seed = 1;
  std::string keep;                    ///< keep the simulator's build here
  std::string simulator = "verilator"; ///< or "icarus"
  bool json = false;
};

struct SynthOptions {
  ExportOptions e;
  std::string target = "generic";
  double freq_mhz = 0;
  int timeout_s = 0;
  bool json = false;
  bool no_parts = false; ///< no Fmax bound from the parts
};

/// The subcommand `name` of `app`, taking a schematic and its parameters
/// into `e`: the start of each of the three commands.
CLI::App* add_export_command(CLI::App& app, const std::string& name, const std::string& description, ExportOptions& e);
/// `e`'s schematic exported; the catalogue's errors as usage errors.
hardware::Export export_for(const ExportOptions& e);

CLI::App* add_verilog(CLI::App& app, VerilogOptions& o);
CLI::App* add_cosim(CLI::App& app, CosimOptions& o);
CLI::App* add_synth(CLI::App& app, SynthOptions& o);
int cmd_verilog(const VerilogOptions& o);
int cmd_cosim(const CosimOptions& o);
int cmd_synth(const SynthOptions& o);

} // namespace hwsim::host
