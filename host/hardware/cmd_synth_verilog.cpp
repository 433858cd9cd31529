// `hwsim synth-verilog FILE... --top NAME`: cells, fit and Fmax of any
// Verilog netlist (host/hardware/synth.hpp).
#include "host/hardware/synth_command.hpp"

#include "host/cli/cli_support.hpp"

#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>

namespace hwsim::host {

CLI::App* add_synth_verilog(CLI::App& app, SynthVerilogOptions& o) {
  hardware::SynthRequest& r = o.request;
  auto* c =
      app.add_subcommand("synth-verilog", "synthesise Verilog with Yosys (and nextpnr on an iCE40): cells, fit, Fmax");
  c->add_option("files", r.files, "the Verilog files (the primitives' modules too: blocks/primitives/verilog/*.v)")
      ->required();
  c->add_option("--top", r.top, "the top module")->required();
  c->add_option("--target", r.target,
                "generic (Yosys's gates and its CMOS area estimate), ice40-hx8k (CT256 package) or ice40-up5k "
                "(SG48, with its DSPs); default generic");
  c->add_option("--clock", r.clock, "the top's clock input (default: clk if it has one, else none)");
  c->add_option("--freq", r.freq_mhz, "nextpnr's target clock in MHz (default 100)");
  c->add_option("--seed", r.seed, "nextpnr's placer seed (default 1)");
  c->add_option("--timeout", r.timeout_s, "seconds the tools may take together (default 600)");
  c->add_option("--readmem-dir", r.readmem_dir,
                "where $readmemh file names are found: Yosys's working directory (default: the current one)");
  c->add_flag("--keep", r.keep, "keep the work directory (scripts, wrapper, logs, netlist) and print its path");
  c->add_flag("--json", o.json, "print JSON: cells of the design, the wrapper and both, fits, Fmax, tools");
  c->footer("The top gets a wrapper with a register on every input and output, so the clock is register to\n"
            "register; the top stays a module of its own, so its cells are counted apart from the wrapper's.\n"
            "Where the pins do not fit the package, the wrapper's pads become a shift chain (3 pins) and the\n"
            "report says so: the cells and Fmax are then the logic's alone. Where the cells do not fit, the\n"
            "report names the resource and gives Yosys's cells, unplaced. The tools run in a directory under\n"
            "$TMPDIR; a tool's failure names its first error line and its log. Method: docs/ARCHITECTURE.md.\n"
            "Examples:\n"
            "  hwsim synth-verilog blocks/primitives/verilog/*.v --top multiplier\n"
            "  hwsim synth-verilog blocks/primitives/verilog/*.v --top multiplier --target ice40-hx8k\n"
            "  hwsim synth-verilog blocks/primitives/verilog/*.v my_block.v --top my_block --target ice40-up5k --json\n"
            "  hwsim synth-verilog netlist/*.v --top fig3_6 --readmem-dir netlist --target ice40-hx8k --keep");
  return c;
}

int cmd_synth_verilog(const SynthVerilogOptions& o) {
  hardware::SynthReport rep;
  try {
    rep = hardware::hwsim_synth(o.request);
  } catch (const hardware::SynthInputError& e) {
    throw UsageError(e.what());
  }
  if (o.json) std::cout << hardware::to_json(rep).dump(2) << "\n";
  else std::cout << hardware::to_text(rep);
  return 0;
}

} // namespace hwsim::host
