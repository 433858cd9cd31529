// A catalogue schematic as Verilog (hwsim/verilog/writer.hpp) and its files
// written together into one folder: what `hwsim verilog` writes, and what
// `hwsim cosim` and `hwsim synth` build on.
#pragma once

#include "blocks/benches/catalogue.hpp"
#include "hwsim/verilog/writer.hpp"

#include <string>
#include <vector>

namespace hwsim::hardware {

/// The primitive library's modules (blocks/primitives/verilog/*.v), built
/// into the binary.
std::span<const EmbeddedFile> verilog_library();

struct Export {
  schematics::Instance bench;
  verilog::Design design;
};

/// Builds schematic `id` with `params` and writes its design. A broken
/// export for tests: the environment's HWSIM_VERILOG_FAULT names a cell
/// kind ("Adder") whose first instance gets a wrong parameter. Throws
/// verilog::ExportError, and the catalogue's errors for a bad id or param.
Export export_schematic(const std::string& id, const schematics::Params& params);

/// Writes every file of `d` into `dir` as one set (io::commit): all, or none
/// and the folder as it was. `option` names the folder in errors ("--out").
void write_design(const verilog::Design& d, const std::string& option, const std::string& dir);

} // namespace hwsim::hardware
