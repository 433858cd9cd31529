// `hwsim synth ID`: a schematic's export through the synthesis driver
// (synth.hpp), with the clocks one result takes and so results per second
// at the clock reached.
#include "host/cli/cli_support.hpp"
#include "host/hardware/export.hpp"
#include "host/hardware/synth.hpp"
#include "host/hardware/tool_run.hpp"
#include "host/hardware/verilog_command.hpp"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

namespace hwsim::host {

void add_export_options(CLI::App* c, ExportOptions& o);
hardware::Export export_for(const ExportOptions& o);

CLI::App* add_synth(CLI::App& app, SynthOptions& o) {
  auto* c = app.add_subcommand("synth", "synthesise a schematic's Verilog export: cells, Fmax, results per second");
  add_export_options(c, o.e);
  c->add_option("--target", o.target, "generic, ice40-hx8k or ice40-up5k (default generic)");
  c->add_option("--freq", o.freq_mhz, "nextpnr's target clock in MHz (default 100)");
  c->add_option("--timeout", o.timeout_s, "seconds the tools may take together (default 600)");
  c->add_flag("--json", o.json, "print JSON: the synthesis report, clocks per result, results per second");
  c->footer("The export (hwsim verilog) through hwsim synth-verilog's driver: a register on every pin, so\n"
            "the clock is register to register. Clocks per result are the bench's on its example input.\n"
            "Examples:\n  hwsim synth fig2_4\n  hwsim synth fig3_3 --target ice40-hx8k\n"
            "  hwsim synth fig3_6 --target ice40-up5k --json");
  return c;
}

int cmd_synth(const SynthOptions& o) {
  auto e = export_for(o.e);
  schematics::Values in;
  default_inputs(*e.bench.top, in);
  const std::uint64_t clocks = std::max<std::uint64_t>(1, e.bench.top->run(in));

  const std::filesystem::path dir = hardware::make_temp_dir("hwsim-synth-");
  struct Remove {
    std::filesystem::path p;
    ~Remove() {
      std::error_code ec;
      std::filesystem::remove_all(p, ec);
    }
  } remove{dir};
  hardware::SynthRequest r;
  for (const auto& f : e.design.files) std::ofstream(dir / f.name) << f.text;
  for (const auto& m : e.design.modules) r.files.push_back((dir / m).string());
  r.top = e.design.top;
  r.target = o.target;
  r.readmem_dir = dir.string();
  if (o.freq_mhz > 0) r.freq_mhz = o.freq_mhz;
  if (o.timeout_s > 0) r.timeout_s = o.timeout_s;
  hardware::SynthReport rep;
  try {
    rep = hardware::hwsim_synth(r);
  } catch (const hardware::SynthInputError& err) {
    throw UsageError(err.what());
  }
  const bool has_rate = rep.fmax_mhz.has_value();
  const double rate = has_rate ? *rep.fmax_mhz * 1e6 / static_cast<double>(clocks) : 0.0;
  if (o.json) {
    nlohmann::json j = hardware::to_json(rep);
    j["schematic"] = o.e.id;
    j["clocks_per_result"] = clocks;
    j["results_per_second"] = has_rate ? nlohmann::json(rate) : nlohmann::json(nullptr);
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << hardware::to_text(rep);
  std::cout << fmt::format("clocks per result: {} (the bench's example input)\n", clocks);
  if (has_rate) std::cout << fmt::format("results per second at Fmax: {:.4g}\n", rate);
  return 0;
}

} // namespace hwsim::host
