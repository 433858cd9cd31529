// `hwsim models`: the specular models side by side — peak |W − cos^n γ| at
// n = 10, 50, 100 from a dense γ sweep through the simulated hardware, clocks
// per pixel as run, and the cost counted from the instances (cost_of). The
// text form is a Markdown table, so it can go into the README as printed.
#include "blocks/benches/bench.hpp"
#include "blocks/benches/ch3/specular.hpp"
#include "host/cli/commands.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <iostream>
#include <nlohmann/json.hpp>

namespace hwsim::host {

namespace {

struct Row {
  std::string id;
  std::vector<std::string> params;
};

constexpr unsigned table_n[] = {10, 50, 100};

} // namespace

int cmd_models(const ModelsOptions& o) {
  // clang-format off
  std::vector<Row> rows{{"fig3_6", {}},  {"fig3_6", {"clamp=sign"}}, {"fig3_7", {}},
                        {"lyon4", {}},   {"lyon8", {}},               {"cosn", {}},
                        {"schlick", {}}, {"schlick", {"newton=0"}}};
  // clang-format on
  if (schematics::find("baseline_specular")) rows.push_back({"baseline_specular", {}});

  nlohmann::json out = nlohmann::json::array();
  std::string text = fmt::format(
      "Specular models against the exact Phong lobe cos^n γ ({} values of γ over 0°–90° through the simulated "
      "hardware{})\n\n",
      o.samples, o.frac_bits ? fmt::format(", frac_bits = {}", o.frac_bits) : "");
  text += "| model | params | peak err n=10 | n=50 | n=100 | clocks/pixel | MUL | adders | cmp | mux | PROM bits |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    auto inst = build(r.id, make_params(r.params, o.frac_bits, ""));
    auto& s = *inst.top;
    const auto cost = schematics::cost_of(s);
    nlohmann::json j = cost_json(cost);
    j["id"] = r.id;
    j["params"] = r.params;
    std::string errs, clocks;
    std::vector<std::uint64_t> clock_list;
    for (unsigned n : table_n) {
      const auto lobe = schematics::specular::sweep_lobe(s, n, o.samples);
      j["peak_err"][std::to_string(n)] = lobe.peak_err;
      j["clocks_per_pixel"][std::to_string(n)] = lobe.max_clocks;
      errs += fmt::format(" {:.3e} |", lobe.peak_err);
      clock_list.push_back(lobe.max_clocks);
    }
    const bool same = std::all_of(clock_list.begin(), clock_list.end(), [&](auto c) { return c == clock_list[0]; });
    for (std::size_t i = 0; i < clock_list.size(); ++i)
      if (i == 0 || !same) clocks += (i ? "/" : "") + std::to_string(clock_list[i]);
    std::string ps;
    for (const auto& p : r.params) ps += (ps.empty() ? "" : " ") + p;
    text += fmt::format("| {} | {} |{} {} | {} | {} | {} | {} | {} |\n", r.id, ps.empty() ? "-" : ps, errs, clocks,
                        cost.multipliers, cost.adders, cost.comparators, cost.muxes, cost.prom_bits);
    out.push_back(j);
  }
  text += "\nclocks/pixel: from start to done, at n = 10/50/100 where they differ; one result a clock when streamed "
          "for the one-clock blocks.\nPROM bits include each sequencer's control PROM. cmp counts comparators "
          "(CMP's boundary words, CMPN, Schlick's exponent bank).\n";
  if (o.json) std::cout << nlohmann::json{{"samples", o.samples}, {"n", table_n}, {"models", out}}.dump(2) << "\n";
  else std::cout << text;
  return 0;
}

} // namespace hwsim::host
