// Synthesis of a Verilog netlist with Yosys and, for the iCE40 targets,
// placement and routing with nextpnr: cells by kind, the device's resources
// used, whether the design fits, and the clock it reaches register to
// register. Works on any netlist (the Verilog library's modules, a
// schematic's export, a hand-written one); docs/ARCHITECTURE.md says how it
// measures.
#pragma once

#include "host/hardware/wrapper.hpp"

#include <map>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace hwsim::hardware {

/// Bad input (an unknown target, a missing file, a top that cannot be
/// wrapped): the caller's fault, exit status 2.
class SynthInputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// A tool that is missing, failed or ran out of time: exit status 1. The
/// message names the tool, its first error line and its log's path.
class SynthToolError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// A device synthesis can target, with its resources (the data sheets'
/// numbers; nextpnr's chip database agrees).
struct Target {
  std::string name;         ///< generic, ice40-hx8k, ice40-up5k
  std::string device;       ///< iCE40HX8K; empty for generic
  std::string package;      ///< ct256
  std::string nextpnr_chip; ///< nextpnr-ice40's device option: --hx8k
  long logic_cells = 0;     ///< LUT4 + flip-flop + carry, each
  long ram_blocks = 0;      ///< SB_RAM40_4K, 4 kbit each
  long dsps = 0;            ///< SB_MAC16
  long pins = 0;            ///< the package's user I/O
  double max_clock_mhz = 0; ///< the highest clock the device is rated for (its PLL's top output)
};

/// The targets, generic first.
const std::vector<Target>& targets();
/// The target named `name`, or nullptr.
const Target* find_target(const std::string& name);

struct SynthRequest {
  std::vector<std::string> files; ///< Verilog-2005 sources
  std::string top;                ///< the top module
  std::string target = "generic";
  std::string clock;       ///< the top's clock input; empty: `clk` if it has one, else none
  std::string readmem_dir; ///< where $readmemh names resolve (Yosys's working directory); empty: the current one
  double freq_mhz = 100;   ///< nextpnr's target clock
  unsigned seed = 1;       ///< nextpnr's placer seed (fixed, so runs repeat)
  double timeout_s = 600;  ///< for all the tools' runs together
  bool keep = false;       ///< keep the work directory (its path in SynthReport::work_dir)
};

/// One netlist's cells: by Yosys's cell type, and summed by role.
struct Cells {
  std::map<std::string, long> kinds;
  long luts = 0;        ///< SB_LUT4
  long carries = 0;     ///< SB_CARRY
  long flip_flops = 0;  ///< SB_DFF* (generic: Yosys's $_*DFF*_ cells)
  long dsps = 0;        ///< SB_MAC16
  long ram_blocks = 0;  ///< SB_RAM40_4K*
  long gates = 0;       ///< generic: cells that are not flip-flops
  long transistors = 0; ///< generic: Yosys's CMOS estimate (stat -tech cmos)
  long ram_bits() const { return ram_blocks * 4096; }
  /// 1 GE = a two-input NAND = 4 transistors in Yosys's CMOS model.
  double gate_equivalents() const { return static_cast<double>(transistors) / 4.0; }
};

/// A resource the design needs more of than the device has.
struct Misfit {
  std::string resource; ///< "I/O pins", "logic cells", "DSPs", "RAM blocks"
  long needed = 0;
  long available = 0;
};

struct SynthReport {
  std::string top;
  Target target;
  std::string clock;   ///< the top's clock port; empty: none
  long input_bits = 0; ///< the top's, the clock not counted
  long output_bits = 0;
  Pads pads = Pads::pins; ///< serial when the pins do not fit the package
  long wrapper_pins = 0;
  Cells design;                   ///< the top alone
  Cells wrapper;                  ///< the wrapper's registers (and serial chain)
  Cells total;                    ///< both, as placed
  bool transistors_exact = true;  ///< generic: every cell had a CMOS estimate
  long io_needed = 0;             ///< the top's pins: its bits and the clock
  long io_used = 0;               ///< as placed (the wrapper's pins)
  bool placed = false;            ///< nextpnr placed and routed it
  long logic_cells_used = 0;      ///< as placed
  std::optional<double> fmax_mhz; ///< the wrapper's clock, register to register
  double freq_mhz = 0;
  unsigned seed = 0;
  std::string fmax_note; ///< what the Fmax leaves out, or why there is none
  bool fits = true;
  std::vector<Misfit> misfits;
  std::string yosys_version, nextpnr_version;
  std::string work_dir; ///< set when kept
  /// "fits", or the misfits: "I/O pins: 50 needed, 39 available".
  std::string fit_reason() const;
};

/// Synthesises `r` (and places and routes it on an iCE40 target); throws
/// SynthInputError or SynthToolError.
SynthReport hwsim_synth(const SynthRequest& r);

/// The report as JSON: numbers as numbers, `fits` with its reason, a
/// `tools` object with the versions.
nlohmann::json to_json(const SynthReport& r);
/// The report as a table for a terminal.
std::string to_text(const SynthReport& r);

} // namespace hwsim::hardware
