// `hwsim verilog ID`: the schematic's netlist as Verilog-2005 files in one
// folder (hwsim/verilog/writer.hpp), written as a set.
#include "host/cli/cli_support.hpp"
#include "host/hardware/export.hpp"
#include "host/hardware/verilog_command.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <iostream>
#include <nlohmann/json.hpp>

namespace hwsim::host {

CLI::App* add_export_command(CLI::App& app, const std::string& name, const std::string& description, ExportOptions& o) {
  auto* c = app.add_subcommand(name, description);
  c->add_option("schematic", o.id, "schematic id (see `hwsim list`)")->required();
  c->add_option("--param", o.params, "schematic parameter NAME=VALUE, e.g. coeffs=fitted (repeatable)");
  c->add_option("--frac-bits", o.frac_bits, "fraction bits of the datapath words")->check(CLI::Range(4, 30));
  c->add_option("--microcode", o.microcode, "this microprogram file instead of the built-in one")
      ->check(CLI::ExistingFile);
  return c;
}

hardware::Export export_for(const ExportOptions& o) {
  const schematics::Params p = make_params(o.params, o.frac_bits, o.microcode);
  build(o.id, p); // the catalogue's errors as usage errors, before any export
  try {
    return hardware::export_schematic(o.id, p);
  } catch (const verilog::ExportError& e) {
    throw std::runtime_error(std::string("verilog export: ") + e.what());
  }
}

CLI::App* add_verilog(CLI::App& app, VerilogOptions& o) {
  auto* c = add_export_command(app, "verilog",
                               "write a schematic as synthesizable Verilog-2005 (one module per device)", o.e);
  c->add_option("--out", o.out, "the folder the files go to (default out/verilog/ID)");
  c->add_flag("--json", o.json, "print JSON: the folder, the files, the top and its ports");
  c->footer("One file per module: the primitive library's modules the schematic uses\n"
            "(blocks/primitives/verilog/), one module per device with hwsim's instance names, its\n"
            "PROMs' and control PROM's contents as $readmemh images beside it (named from the folder\n"
            "the simulator runs in). The top's inputs are the host's words, clk and start; its outputs\n"
            "every register of the top device and every net nothing inside reads.\n"
            "Examples:\n  hwsim verilog fig3_3\n  hwsim verilog fig4_10 --param method=angular --out rtl\n"
            "  verilator --lint-only -Wall out/verilog/fig3_3/*.v --top-module fig3_3");
  return c;
}

int cmd_verilog(const VerilogOptions& o) {
  const std::string dir = o.out.empty() ? "out/verilog/" + o.e.id : o.out;
  auto e = export_for(o.e);
  hardware::write_design(e.design, "--out", dir);
  const auto& d = e.design;
  std::size_t images = 0, lib = 0;
  for (const auto& f : d.files) images += f.name.ends_with(".hex");
  for (const auto& f : d.files)
    for (const EmbeddedFile& l : hardware::verilog_library())
      if (std::string(l.path).ends_with("/" + f.name)) ++lib;
  if (o.json) {
    nlohmann::json j{{"schematic", o.e.id}, {"folder", dir}, {"top", d.top}, {"modules", d.modules}};
    nlohmann::json files = nlohmann::json::array(), in = nlohmann::json::array();
    for (const auto& f : d.files) files.push_back(f.name);
    for (const auto& i : d.inputs) in.push_back({{"name", i.name}, {"width", i.width}, {"clock", i.clock}});
    j["files"] = files;
    j["inputs"] = in;
    j["signals"] = d.probes.size();
    nlohmann::json inside = nlohmann::json::array();
    for (const Signal* s : d.unprobed) inside.push_back(s->path());
    j["signals_inside_blocks"] = inside;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << fmt::format("{}: {} files in {}/ — top module {}, {} device module{}, {} library module{}, {} memory "
                           "image{}\n",
                           o.e.id, d.files.size(), dir, d.top, d.modules.size() - lib,
                           d.modules.size() - lib == 1 ? "" : "s", lib, lib == 1 ? "" : "s", images,
                           images == 1 ? "" : "s");
  std::string ins;
  for (const auto& i : d.inputs)
    ins += (ins.empty() ? "" : ", ") + (i.width == 1 ? i.name : fmt::format("{}[{}]", i.name, i.width));
  std::cout << "inputs: " << ins << "\n";
  std::cout << fmt::format("signals: {} of hwsim's {} have a word in the export{}\n", d.probes.size(),
                           d.probes.size() + d.unprobed.size(),
                           d.unprobed.empty() ? "" : " (the rest: a block's inner state, or pins left unconnected)");
  return 0;
}

} // namespace hwsim::host
