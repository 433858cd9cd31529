// `hwsim cosim ID`: the export under Verilator (or Icarus) beside hwsim,
// every signal compared after every clock (cosim.hpp); `hwsim synth ID`: the export
// through the synthesis driver (synth.hpp) with the bench's clocks per
// result.
#include "host/cli/cli_support.hpp"
#include "host/hardware/cosim.hpp"
#include "host/hardware/tool_run.hpp"
#include "host/hardware/verilog_command.hpp"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <nlohmann/json.hpp>

namespace hwsim::host {

CLI::App* add_cosim(CLI::App& app, CosimOptions& o) {
  auto* c = add_export_command(
      app, "cosim", "run a schematic's Verilog export under Verilator (or Icarus) in lock-step with hwsim", o.e);
  c->add_option("--clocks", o.clocks, "clocks to compare (default 10000)")->check(CLI::Range(1ull, 1ull << 40));
  c->add_option("--seed", o.seed, "seed of the bench's random sweep inputs");
  c->add_option("--simulator", o.simulator,
                "verilator (default) or icarus (iverilog -g2005 and vvp: slower, for shorter runs)")
      ->check(CLI::IsMember({"verilator", "icarus"}));
  c->add_option("--keep", o.keep, "build in this folder and keep it (the export, the harness, the simulator's logs)");
  c->add_flag("--json", o.json, "print JSON: clocks, signals, the first divergence, times, the simulator's version");
  c->footer("Both sides get the same words: the bench's sweep inputs, one computation after another\n"
            "(load, start, clock until done, the next), the host's pins before and after every rising\n"
            "edge. After each clock every hwsim signal with a word in the export is compared by its\n"
            "hierarchical name; the first that differs is printed with both words, exit status 1.\n"
            "Examples:\n  hwsim cosim fig3_3\n  hwsim cosim fig4_10 --param method=angular --clocks 100000\n"
            "  hwsim cosim fig3_2 --simulator icarus --clocks 2000");
  return c;
}

int cmd_cosim(const CosimOptions& o) {
  auto e = export_for(o.e);
  hardware::CosimRequest r;
  r.clocks = o.clocks;
  r.seed = o.seed;
  const bool icarus = o.simulator == "icarus";
  if (icarus) r.simulator = hardware::Simulator::icarus;
  if (!o.keep.empty()) r.work = o.keep;
  hardware::CosimResult res;
  try {
    res = hardware::cosim(e, r);
  } catch (const hardware::SynthToolError& err) {
    throw std::runtime_error(err.what());
  }
  if (o.json) {
    // clang-format off
    nlohmann::json j{{"schematic", o.e.id}, {"clocks", res.clocks}, {"signals", res.signals},
                     {"signals_inside_blocks", res.inside_blocks}, {"computations", res.computations},
                     {"agree", !res.first}, {"build_s", res.build_s}, {"run_s", res.run_s},
                     {"simulator", icarus ? "icarus" : "verilator"}, {icarus ? "icarus" : "verilator", res.simulator}};
    // clang-format on
    if (res.first)
      // clang-format off
      j["divergence"] = {{"signal", res.first->signal}, {"verilog", res.first->verilog}, {"clock", res.first->clock},
                         {"hwsim", res.first->hwsim}, {icarus ? "icarus" : "verilator", res.first->rtl}};
    // clang-format on
    std::cout << j.dump(2) << "\n";
  } else if (res.first) {
    const auto& f = *res.first;
    const int digits = (f.width + 3) / 4;
    std::cout << fmt::format("{}: diverges at clock {}: {} is {:0{}x} in hwsim, {:0{}x} in Verilog ({}); {} clocks "
                             "agreed before\n",
                             o.e.id, f.clock, f.signal, f.hwsim, digits, f.rtl, digits, f.verilog, res.clocks);
  } else {
    std::cout << fmt::format(
        "{}: {} clocks, {} signals agree ({} computations; {} build {:.1f} s, run {:.1f} "
        "s{})\n",
        o.e.id, res.clocks, res.signals, res.computations, icarus ? "Icarus" : "Verilator", res.build_s, res.run_s,
        res.inside_blocks == 0 ? std::string()
                               : fmt::format("; {} with no word in the export: a block's inner state, unconnected "
                                             "pins",
                                             res.inside_blocks));
  }
  return res.first ? 1 : 0;
}

} // namespace hwsim::host
