// `hwsim claims`: the thesis's claims C1–C11 measured, one row each with a
// verdict; `--hardware` the cost of each complete method instead.
#include "host/cli/commands.hpp"
#include "host/cli/progress.hpp"
#include "host/report/claims.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <iostream>

namespace hwsim::host {

namespace {

/// Wraps `text` to `width` columns, each line after the first indented.
std::string wrap(const std::string& text, std::size_t width, const std::string& indent) {
  std::string out, line;
  std::size_t line_len = 0; // in code points
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    if (line_len > 0 && line_len + 1 + display_width(word) > width) {
      out += line + "\n" + indent;
      line.clear();
      line_len = 0;
    }
    line += (line_len ? " " : "") + word;
    line_len += (line_len ? 1 : 0) + display_width(word);
    start = end + 1;
  }
  return out + line;
}

std::string cost_text(const std::vector<claims::MethodCost>& ms) {
  std::string t = "Hardware cost per complete method (normal path + specular model); clocks measured by running "
                  "each schematic, GE by the model in host/report/claims_cost.cpp\n";
  t += fmt::format("{:<22} {:>8} {:>8} {:>4} {:>4} {:>11} {:>4} {:>4} {:>9} {:>8} {:>14}  {:<16}  {}\n", "method",
                   "clk/pix", "latency", "MUL", "Sm", "RG (bits)", "MS", "CMP", "PROM b", "kGE", "fig4_10 kGE",
                   "host/span", "PROM words × bits");
  for (const auto& m : ms) {
    if (!m.complete) {
      std::string missing;
      for (const auto& s : m.stages)
        if (!s.available) missing += (missing.empty() ? "" : ", ") + s.id + " (" + s.note + ")";
      t += fmt::format("{:<22} not available: {}\n", m.name, missing);
      continue;
    }
    t += fmt::format("{:<22} {:>8.2f} {:>8.1f} {:>4} {:>4} {:>11} {:>4} {:>4} {:>9} {:>8.1f} {:>14}  {}  {}\n", m.name,
                     m.clocks_per_pixel, m.latency, m.multipliers, m.adders,
                     fmt::format("{} ({})", m.registers, m.register_bits), m.muxes, m.comparators, m.prom_bits,
                     m.ge / 1000,
                     m.subsystem.available
                         ? fmt::format("{:.1f} ({:.2f} clk)", m.subsystem.gates.ge / 1000, m.subsystem.clocks_per_pixel)
                         : "—",
                     pad_right(m.host.short_ops(), 16), m.prom_words);
  }
  t += "(fig4_10 kGE: the whole Fig. 4.10 subsystem built for the method, with its own H, highlight and colour "
       "blocks; its clocks a pixel for one light)\n";
  if (!ms.empty() && !ms.front().host.what.empty())
    t += fmt::format("(host/span: software work in double per span and light that no gate count above includes — "
                     "{}: {}; done by the host for every method, not by the hardware)\n",
                     ms.front().host.what, ms.front().host.ops());
  t += "\nStages\n";
  for (const auto& m : ms)
    for (const auto& s : m.stages)
      t += fmt::format("  {:<22} {:<14} ×{} {:<16} {}\n", m.name, s.id, s.count, s.role,
                       s.available ? fmt::format("{:.2f} clk/pix, latency {:.1f}, {:.1f} kGE{}", s.clocks_per_pixel,
                                                 s.latency, s.gates.ge / 1000, s.note.empty() ? "" : " — " + s.note)
                                   : s.note);
  return t;
}

nlohmann::json cost_json(const std::vector<claims::MethodCost>& ms) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& m : ms) {
    nlohmann::json st = nlohmann::json::array();
    for (const auto& s : m.stages)
      // clang-format off
      st.push_back({{"id", s.id}, {"role", s.role}, {"count", s.count}, {"available", s.available},
                    {"clocks_per_pixel", s.clocks_per_pixel}, {"latency", s.latency}, {"ge", s.gates.ge},
                    {"note", s.note}});
    // clang-format on
    // clang-format off
    a.push_back({{"method", m.name}, {"normals", m.normals}, {"specular", m.specular}, {"complete", m.complete},
                 {"clocks_per_pixel", m.clocks_per_pixel}, {"latency", m.latency}, {"multipliers", m.multipliers},
                 {"adders", m.adders}, {"registers", m.registers}, {"register_bits", m.register_bits},
                 {"muxes", m.muxes}, {"comparators", m.comparators}, {"prom_bits", m.prom_bits},
                 {"prom_words", m.prom_words}, {"ge", m.ge}, {"stages", st},
                 {"host_work", {{"what", m.host.what}, {"per", "span and light"}, {"multiplications", m.host.mul},
                                {"additions", m.host.add}, {"divisions", m.host.div}, {"square_roots", m.host.sqrt},
                                {"in_gate_count", false}}},
                 {"subsystem", {{"available", m.subsystem.available}, {"params", m.subsystem.params},
                                {"clocks_per_pixel", m.subsystem.clocks_per_pixel}, {"latency", m.subsystem.latency},
                                {"ge", m.subsystem.gates.ge}, {"multipliers", m.subsystem.gates.cost.multipliers},
                                {"note", m.subsystem.note}}}});
    // clang-format on
  }
  return {{"methods", a}};
}

} // namespace

int cmd_claims(const ClaimsOptions& co) {
  if (co.hardware) {
    const auto ms = claims::method_costs();
    std::cout << (co.json ? cost_json(ms).dump(2) + "\n" : cost_text(ms));
    return 0;
  }
  claims::SpeedResults storage;
  claims::Options options;
  as_usage_error("--bench", [&] { options = claims::make_options(co.bench, co.samples, storage, !co.formulas); });
  const claims::Evaluation ev = [&] {
    Progress progress("claims");
    return claims::evaluate(options);
  }();
  if (co.json) {
    std::cout << claims::claims_json(ev.claims).dump(2) << "\n";
    return 0;
  }
  std::string t = "The thesis's claims (docs/THESIS.md §6), measured\n\n";
  for (const auto& c : ev.claims) {
    t += fmt::format("{:<4} {:<12} {:<9} {}\n", c.id, claims::verdict_name(c.verdict), c.where,
                     wrap(c.claimed, 89, std::string(27, ' ')));
    t += "     measured: " + wrap(c.finding, 96, std::string(15, ' ')) + "\n";
    t += "     how:      " + wrap(c.method, 96, std::string(15, ' ')) + "\n\n";
  }
  t += fmt::format("CPU timings: {}{}; {}, {}\n", ev.speed.source,
                   ev.speed.file.empty() ? "" : ", read from " + ev.speed.file, ev.speed.compiler, ev.speed.flags);
  t +=
      fmt::format("  {:<10} {:<12} {:>9} {:>9} {:>9} {:>5}\n", "workload", "kernel", "ns median", "min", "max", "runs");
  for (const auto& x : ev.speed.timings)
    t += fmt::format("  {:<10} {:<12} {:>9.3f} {:>9.3f} {:>9.3f} {:>5}\n", x.workload, x.kernel, x.ns_per_item,
                     *std::min_element(x.runs.begin(), x.runs.end()), *std::max_element(x.runs.begin(), x.runs.end()),
                     x.runs.size());
  t += fmt::format("  ratios (baseline ÷ method): of the fastest runs, over each kernel's fastest eighth (what a "
                   "verdict is judged on: reproduced where it lies at or above {:.0f} % of the claimed factor), over "
                   "all runs:",
                   100 * claims::kSpeedTolerance);
  t += fmt::format("\n    {:<4} {:<9} {:>11}   {:<12} {:>7} {:>15} {:>7} {:>7} {:>5}", "", "workload", "baseline",
                   "method", "fastest", "fastest 1/8", "min", "max", "runs");
  for (const auto& r : claims::speed_ratios(ev.speed))
    t += fmt::format("\n    {:<4} {:<9} {:>11} ÷ {:<12} {:>6.2f}× {:>6.2f}–{:<6.2f}×  {:>6.2f}× {:>6.2f}× {:>5}",
                     r.claim, r.workload, r.baseline, r.method, r.ratio, r.lo, r.hi, r.min, r.max, r.runs);
  t += "\n\nHardware cost per method: hwsim claims --hardware\n";
  std::cout << t;
  return 0;
}

} // namespace hwsim::host
