// The synthesis report as JSON and as a table: the design alone, the
// wrapper's registers and the two together, beside what the device has.
#include "host/hardware/synth.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace hwsim::hardware {

using nlohmann::json;

namespace {

bool generic(const SynthReport& r) { return r.target.device.empty(); }

json cells_json(const Cells& c, bool gates) {
  json j;
  if (gates) {
    j["gates"] = c.gates;
    j["flip_flops"] = c.flip_flops;
    j["transistors"] = c.transistors;
    j["gate_equivalents"] = c.gate_equivalents();
  } else {
    j["luts"] = c.luts;
    j["carries"] = c.carries;
    j["flip_flops"] = c.flip_flops;
    j["dsps"] = c.dsps;
    j["ram_blocks"] = c.ram_blocks;
    j["ram_bits"] = c.ram_bits();
  }
  j["kinds"] = c.kinds;
  return j;
}

const char* pads_name(Pads p) { return p == Pads::pins ? "pins" : "serial"; }

} // namespace

json to_json(const SynthReport& r) {
  const bool g = generic(r);
  json j;
  j["top"] = r.top;
  j["target"] = r.target.name;
  if (!g) {
    j["device"] = r.target.device;
    j["package"] = r.target.package;
  }
  j["clock"] = r.clock.empty() ? json(nullptr) : json(r.clock);
  j["ports"] = {{"input_bits", r.input_bits}, {"output_bits", r.output_bits}};
  j["fits"] = r.fits;
  j["reason"] = r.fit_reason();
  j["misfits"] = json::array();
  for (const Misfit& m : r.misfits)
    j["misfits"].push_back({{"resource", m.resource}, {"needed", m.needed}, {"available", m.available}});
  j["design"] = cells_json(r.design, g);
  j["wrapper"] = cells_json(r.wrapper, g);
  j["wrapper"]["pads"] = pads_name(r.pads);
  j["wrapper"]["pins"] = r.wrapper_pins;
  j["total"] = cells_json(r.total, g);
  if (g) {
    j["transistors_exact"] = r.transistors_exact;
  } else {
    // clang-format off
    j["available"] = {{"logic_cells", r.target.logic_cells},
                      {"ram_blocks", r.target.ram_blocks},
                      {"dsps", r.target.dsps},
                      {"pins", r.target.pins}};
    // clang-format on
    j["io"] = {{"needed", r.io_needed}, {"used", r.io_used}, {"available", r.target.pins}};
    j["placed"] = r.placed;
    j["logic_cells_used"] = r.logic_cells_used;
    j["fmax_mhz"] = r.fmax_mhz ? json(*r.fmax_mhz) : json(nullptr);
    j["fmax_note"] = r.fmax_note;
    j["freq_target_mhz"] = r.freq_mhz;
    j["seed"] = r.seed;
  }
  j["tools"] = {{"yosys", r.yosys_version}};
  if (!g) j["tools"]["nextpnr-ice40"] = r.nextpnr_version;
  if (!r.work_dir.empty()) j["work_dir"] = r.work_dir;
  return j;
}

std::string to_text(const SynthReport& r) {
  const bool g = generic(r);
  std::string s;
  if (g) s += fmt::format("{} in Yosys's generic gates (no device)\n", r.top);
  else
    s +=
        fmt::format("{} on {} ({}, {}): {}\n", r.top, r.target.name, r.target.device, r.target.package, r.fit_reason());
  s += fmt::format("  clock {}; {} input and {} output bits, each through a register of the wrapper",
                   r.clock.empty() ? "(none: a combinational top)" : r.clock, r.input_bits, r.output_bits);
  s += r.pads == Pads::pins ? "\n" : fmt::format(" ({} pins: a shift chain for the pads)\n", r.wrapper_pins);
  s += "\n";
  auto row = [&](const std::string& what, long d, long w, long t, const std::string& dev = "") {
    s += fmt::format("  {:<22}{:>9}{:>9}{:>9}", what, d, w, t);
    s += dev.empty() ? "\n" : fmt::format("{:>9}\n", dev);
  };
  s += fmt::format("  {:<22}{:>9}{:>9}{:>9}", "", "design", "wrapper", "total");
  s += g ? "\n" : fmt::format("{:>9}\n", "device");
  if (g) {
    for (const auto& [kind, n] : r.total.kinds) {
      const auto d = r.design.kinds.find(kind), w = r.wrapper.kinds.find(kind);
      row(kind, d != r.design.kinds.end() ? d->second : 0, w != r.wrapper.kinds.end() ? w->second : 0, n);
    }
    row("flip-flops", r.design.flip_flops, r.wrapper.flip_flops, r.total.flip_flops);
    row("gates", r.design.gates, r.wrapper.gates, r.total.gates);
    row(r.transistors_exact ? "transistors (CMOS)" : "transistors (at least)", r.design.transistors,
        r.wrapper.transistors, r.total.transistors);
    s += fmt::format("  {:<22}{:>9.0f}{:>9.0f}{:>9.0f}\n\n", "gate equivalents", r.design.gate_equivalents(),
                     r.wrapper.gate_equivalents(), r.total.gate_equivalents());
  } else {
    const Target& t = r.target;
    row("LUTs (SB_LUT4)", r.design.luts, r.wrapper.luts, r.total.luts);
    row("carries (SB_CARRY)", r.design.carries, r.wrapper.carries, r.total.carries);
    row("flip-flops (SB_DFF*)", r.design.flip_flops, r.wrapper.flip_flops, r.total.flip_flops);
    row("DSPs (SB_MAC16)", r.design.dsps, r.wrapper.dsps, r.total.dsps, std::to_string(t.dsps));
    row("RAM blocks (4 kbit)", r.design.ram_blocks, r.wrapper.ram_blocks, r.total.ram_blocks,
        std::to_string(t.ram_blocks));
    if (r.placed) s += fmt::format("  {:<22}{:>27}{:>9}\n", "logic cells (placed)", r.logic_cells_used, t.logic_cells);
    else s += fmt::format("  {:<22}{:>27}{:>9}\n", "logic cells", "not placed", t.logic_cells);
    s += fmt::format("  {:<22}{:>27}{:>9}\n", "I/O pins needed", r.io_needed, t.pins);
    if (r.placed) s += fmt::format("  {:<22}{:>27}\n", "I/O pins placed", r.io_used);
    s += "\n";
    if (r.fmax_mhz)
      s += fmt::format("  Fmax {:.2f} MHz, register to register (nextpnr's target {:g} MHz, seed {})\n", *r.fmax_mhz,
                       r.freq_mhz, r.seed);
    else s += "  Fmax: none\n";
    if (!r.fmax_note.empty()) s += fmt::format("  ({})\n", r.fmax_note);
  }
  s += fmt::format("  yosys {}{}\n", r.yosys_version, g ? "" : ", nextpnr-ice40 " + r.nextpnr_version);
  if (!r.work_dir.empty()) s += fmt::format("  work directory: {}\n", r.work_dir);
  return s;
}

} // namespace hwsim::hardware
