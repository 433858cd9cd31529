// `hwsim summary`: every scheme of a chapter side by side — measured error
// at default formats, clocks per output and cost — as text or Markdown (the
// README's tables are this command's output).
#include "blocks/benches/bench.hpp"
#include "host/cli/sweep_core.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <iostream>
#include <nlohmann/json.hpp>

namespace hwsim::host {

namespace {
int chapter_of(const std::string& id) {
  if (id.rfind("fig2_", 0) == 0 || id == "h" || id == "baseline_norm") return 2;
  if (id.rfind("fig3_", 0) == 0 || id == "cosn" || id.rfind("lyon", 0) == 0 || id == "schlick" ||
      id == "baseline_specular")
    return 3;
  return 0;
}
} // namespace

int cmd_summary(int chapter, std::size_t samples, bool markdown, bool json) {
  struct Row {
    std::string id, figure, variant, output, error, clocks, cost;
    nlohmann::json j;
  };
  std::vector<Row> rows;
  std::vector<std::string> warnings; // what a reader of the numbers must know, as sweep gives it
  for (const auto& e : schematics::catalogue()) {
    if (chapter != 0 && chapter_of(e.info.id) != chapter) continue;
    RunOptions run;
    run.id = e.info.id;
    const SweepPlan plan = plan_sweep(run);
    const auto inst = build(e.info.id, {});
    const auto c = schematics::cost_of(*inst.top);
    const std::string cost = fmt::format("{} MUL, {} add, {} reg ({} b), PROM {} b", c.multipliers, c.adders,
                                         c.registers, c.register_bits, c.prom_bits);
    for (std::size_t v = 0; v < plan.variant_params.size(); ++v) {
      const auto r =
          sweep_variant(run, plan.variant_params[v], plan.variant_names[v], samples, 1, plan.ranges, nullptr);
      for (auto& w :
           sweep_warnings(r, e.info.id + (plan.variant_names[v].empty() ? "" : " " + plan.variant_names[v]) + ": "))
        warnings.push_back(std::move(w));
      for (const auto& st : r.outputs) {
        Row row;
        row.id = e.info.id;
        row.figure = e.info.figure;
        // The parameter with its value (newton=1, d=0.02): a bare value says little.
        row.variant = plan.variant_names[v].empty() ? "-" : plan.variant_names[v];
        row.output = st.name;
        const std::string abs = text_or_dash(st.err.max_abs(), "{:.3e}");
        row.error = st.direction ? fmt::format("{} ({:.4f}°, |N| {:.1e})", abs, st.max_angle_deg, st.max_len_err) : abs;
        const double cpo = r.results ? double(r.clocks) / double(r.results) : 0.0;
        row.clocks = fmt::format("{:.2f}", cpo);
        row.cost = cost;
        // clang-format off
        row.j = {{"id", row.id}, {"figure", row.figure}, {"variant", row.variant}, {"output", st.name},
                 {"max_abs", json_or_null(st.err.max_abs())}, {"max_rel", json_or_null(st.err.max_rel())},
                 {"rel_skipped", st.err.rel_skipped()}, {"no_reference", st.err.no_reference()}, {"clocks_per_output", cpo},
                 {"multipliers", c.multipliers}, {"adders", c.adders}, {"registers", c.registers},
                 {"register_bits", c.register_bits}, {"prom_bits", c.prom_bits}, {"samples", r.runs}};
        // clang-format on
        if (st.direction) {
          row.j["max_angle_deg"] = st.max_angle_deg;
          row.j["max_length_err"] = st.max_len_err;
        }
        rows.push_back(std::move(row));
      }
    }
  }
  if (json) {
    nlohmann::json a = nlohmann::json::array();
    for (auto& r : rows) a.push_back(r.j);
    nlohmann::json j{{"chapter", chapter}, {"samples", samples}, {"rows", a}};
    if (!warnings.empty()) j["warnings"] = warnings;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::string out;
  if (markdown) {
    out += "| scheme | figure | variant | output | max abs error (angle, length) | clocks/output | cost |\n";
    out += "|---|---|---|---|---|---|---|\n";
    // A '|' inside a cell (the length |N|) would end it: escape it.
    const auto cell = [](std::string s) {
      for (std::size_t p = 0; (p = s.find('|', p)) != std::string::npos; p += 2) s.insert(p, "\\");
      return s;
    };
    for (auto& r : rows)
      out += fmt::format("| `{}` | {} | {} | {} | {} | {} | {} |\n", r.id, cell(r.figure), cell(r.variant), r.output,
                         cell(r.error), r.clocks, cell(r.cost));
  } else {
    // Each column as wide as its widest cell (characters, not bytes: "§", "°").
    Row head{"scheme", "figure", "variant", "output", "max abs error (angle, length)", "clk/out", "cost", {}};
    std::size_t w[6] = {};
    const auto widen = [&](const Row& r) {
      const std::string* cells[] = {&r.id, &r.figure, &r.variant, &r.output, &r.error, &r.clocks};
      for (int k = 0; k < 6; ++k) w[k] = std::max(w[k], display_width(*cells[k]));
    };
    widen(head);
    for (const auto& r : rows) widen(r);
    const auto line = [&](const Row& r) {
      const std::string* cells[] = {&r.id, &r.figure, &r.variant, &r.output, &r.error};
      std::string l;
      for (int k = 0; k < 5; ++k) l += pad_right(*cells[k], w[k] + 1);
      return l + std::string(w[5] - display_width(r.clocks), ' ') + r.clocks + "  " + r.cost + "\n";
    };
    out += line(head);
    for (auto& r : rows) out += line(r);
  }
  out += fmt::format("({} samples per scheme and variant, seed 1, default formats)\n", samples);
  std::cout << out;
  return 0;
}

} // namespace hwsim::host
