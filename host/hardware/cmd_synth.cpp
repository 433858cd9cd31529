// `hwsim synth ID`: a schematic's export through the synthesis driver
// (synth.hpp), with the clocks one result takes and so results per second
// at the clock reached.
#include "host/cli/cli_support.hpp"
#include "host/hardware/export.hpp"
#include "host/hardware/synth.hpp"
#include "host/hardware/synth_parts.hpp"
#include "host/hardware/tool_run.hpp"
#include "host/hardware/verilog_command.hpp"
#include "hwsim/compiled/compiled.hpp"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

namespace hwsim::host {

CLI::App* add_synth(CLI::App& app, SynthOptions& o) {
  auto* c =
      add_export_command(app, "synth", "synthesise a schematic's Verilog export: cells, Fmax, results per second", o.e);
  c->add_option("--target", o.target, "generic, ice40-hx8k or ice40-up5k (default generic)");
  c->add_option("--freq", o.freq_mhz, "nextpnr's target clock in MHz (default 100)");
  c->add_option("--timeout", o.timeout_s, "seconds the tools may take together (default 600)");
  c->add_flag("--json", o.json, "print JSON: the synthesis report, clocks per result, results per second");
  c->add_flag("--no-parts", o.no_parts, "no Fmax bound from the parts when the whole does not fit");
  c->footer("The export (hwsim verilog) through hwsim synth-verilog's driver: a register on every pin, so\n"
            "the clock is register to register. Clocks per result are the bench's on its example input.\n"
            "On an iCE40 that cannot hold the whole, each of its parts (the devices the export writes as\n"
            "sub-modules) is placed alone, on the other iCE40 where the chosen one does not hold it, and the\n"
            "least of their Fmax is an upper bound of the whole's (the paths between parts not in it);\n"
            "results are kept in hwsim's cache by the part's text, so a part shared by methods is placed once.\n"
            "Examples:\n  hwsim synth fig2_4\n  hwsim synth fig3_3 --target ice40-hx8k\n"
            "  hwsim synth fig3_6 --target ice40-up5k --json");
  return c;
}

namespace {

// Clocks per pixel of a span (fig4_10's input m, both ends included): the
// slope of the span's clocks from 9 to 33 pixels, the set-up left out.
std::optional<double> clocks_per_pixel(const schematics::Instance& bench) {
  schematics::Values in;
  default_inputs(*bench.top, in);
  if (!in.count("m") || bench.top->info().id != "fig4_10") return std::nullopt;
  in["m"] = {9};
  const auto c9 = bench.top->run(in);
  in["m"] = {33};
  const auto c33 = bench.top->run(in);
  if (c33 <= c9) return std::nullopt;
  return static_cast<double>(c33 - c9) / 24.0;
}

} // namespace

int cmd_synth(const SynthOptions& o) {
  if (hardware::find_target(o.target) == nullptr) {
    std::string names;
    for (const auto& t : hardware::targets()) names += (names.empty() ? "" : ", ") + t.name;
    throw UsageError(fmt::format("--target '{}': no such target (targets: {})", o.target, names));
  }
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
  // The whole placed nowhere: its parts one by one, for a bound.
  std::optional<hardware::FmaxBound> bound;
  const bool ice40 = !hardware::fallback_target(o.target).empty();
  if (ice40 && !rep.placed && !o.no_parts) {
    hardware::PartsRequest pr;
    for (const auto& f : e.design.files) pr.files.push_back({f.name, f.text});
    for (const auto& f : hardware::verilog_library())
      pr.library.push_back(std::filesystem::path(f.path).filename().string());
    pr.top = e.design.top;
    pr.top_path = e.design.top;
    pr.target = o.target;
    pr.cache = std::filesystem::path(compiled::cache_dir()) / "synth-parts";
    pr.cache_key = fmt::format("parts-1 yosys {} nextpnr {} freq {:g} seed {}", rep.yosys_version, rep.nextpnr_version,
                               r.freq_mhz, r.seed);
    bound = hardware::fmax_bound(pr, [&](const std::string& top, const std::string& target) {
      hardware::SynthRequest pq = r;
      pq.top = top;
      pq.target = target;
      if (!o.json) std::cerr << fmt::format("hwsim synth: placing {} on {}\n", top, target);
      return hardware::hwsim_synth(pq);
    });
  }
  const std::optional<double> cpp = clocks_per_pixel(e.bench);
  const bool has_bound = bound && bound->fmax_mhz;

  const bool has_rate = rep.fmax_mhz.has_value();
  const double rate = has_rate ? *rep.fmax_mhz * 1e6 / static_cast<double>(clocks) : 0.0;
  if (o.json) {
    nlohmann::json j = hardware::to_json(rep);
    j["schematic"] = o.e.id;
    j["clocks_per_result"] = clocks;
    j["results_per_second"] = has_rate ? nlohmann::json(rate) : nlohmann::json(nullptr);
    if (bound) {
      j["fmax_bound"] = hardware::to_json(*bound);
      j["results_per_second_at_bound"] =
          has_bound ? nlohmann::json(*bound->fmax_mhz * 1e6 / static_cast<double>(clocks)) : nlohmann::json(nullptr);
    }
    if (cpp) {
      j["clocks_per_pixel"] = *cpp;
      j["pixels_per_second"] = has_rate ? nlohmann::json(*rep.fmax_mhz * 1e6 / *cpp) : nlohmann::json(nullptr);
      if (bound)
        j["pixels_per_second_at_bound"] =
            has_bound ? nlohmann::json(*bound->fmax_mhz * 1e6 / *cpp) : nlohmann::json(nullptr);
    }
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << hardware::to_text(rep);
  std::cout << fmt::format("clocks per result: {} (the bench's example input)\n", clocks);
  if (has_rate) std::cout << fmt::format("results per second at Fmax: {:.4g}\n", rate);
  if (bound) {
    std::cout << "\n" << hardware::to_text(*bound);
    if (has_bound)
      std::cout << fmt::format("results per second at the bound: at most {:.4g}\n",
                               *bound->fmax_mhz * 1e6 / static_cast<double>(clocks));
  }
  if (cpp) {
    std::cout << fmt::format("clocks per pixel: {:.2f} (a span's clocks from 9 to 33 pixels, their slope)\n", *cpp);
    if (has_rate) std::cout << fmt::format("pixels per second at Fmax: {:.4g}\n", *rep.fmax_mhz * 1e6 / *cpp);
    if (has_bound)
      std::cout << fmt::format("pixels per second at the bound: at most {:.4g}\n", *bound->fmax_mhz * 1e6 / *cpp);
  }
  return 0;
}

} // namespace hwsim::host
