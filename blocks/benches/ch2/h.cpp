// The bench of h.
#include "blocks/benches/ch2/h.hpp"

#include <fmt/format.h>

namespace hwsim::schematics {

const std::vector<approx::CoeffSet>& h_coefficient_sets() {
  // Remez fits take a few tens of milliseconds: fit once, not per netlist.
  static const std::vector<approx::CoeffSet> sets = approx::h_sets();
  return sets;
}

const approx::CoeffSet& h_coefficient_set(const std::string& name) {
  for (const auto& s : h_coefficient_sets())
    if (s.name == name) return s;
  std::string names;
  for (const auto& s : h_coefficient_sets()) names += (names.empty() ? "" : ", ") + s.name;
  throw InputError(fmt::format("coeffs must name an h coefficient set ({}), not '{}'", names, name));
}

std::vector<std::string> h_sweep_sets() {
  return {"thesis-3", "minimax-abs-2", "minimax-rel-2", "minimax-abs-3", "minimax-rel-3"};
}

const approx::CoeffSet& h_set(ParamReader& r) {
  std::vector<std::string> names;
  for (const auto& s : h_coefficient_sets()) names.push_back(s.name);
  return h_coefficient_set(r.choice("coeffs", names, "thesis-3"));
}

HBench::HBench(Simulator& sim, ParamReader r)
    : set_(h_set(r)), frac_(r.whole("frac_bits", 16, 4, 30)), dev(sim, "h", set_.a, frac_) {
  attach(dev, r);
}

std::vector<Pin> HBench::pins() const {
  return {
      input("r", {&dev.r}, "r = N_l·N_p = cos ψ", 0, 1, "[0, 1] (spans up to 90°)", {0.5}),
      output("h", {&dev.h.h()}, fmt::format("h(r) ≈ 1/sqrt(2(1 + r)) (H.Sm{}.sum)", dev.h.degree())),
  };
}

std::pair<std::string, std::vector<std::string>> HBench::sweep_variants() const { return {"coeffs", h_sweep_sets()}; }

// The exact value; NaN at r ≤ −1, where h does not exist (run has warned).
Values HBench::reference(const Values& in) const { return {{"h", {approx::h_of_r(in.at("r").at(0))}}}; }

std::vector<Table> HBench::sweep_analysis(std::size_t) {
  // The polynomials themselves, in double, against the thesis's claims for
  // its polynomial of the same degree (C4, C5 of docs/THESIS.md §6). The error
  // table above adds the hardware's rounding to these.
  Table t;
  t.title = "h(r) coefficient sets on [0, 1], in double (100001 points), against the thesis's claims";
  t.columns = {"set", "source", "coefficients a0..ad", "max abs", "at r", "max rel", "claimed abs", "claimed rel"};
  for (const auto& s : h_coefficient_sets()) {
    std::string a;
    for (double v : s.a) a += (a.empty() ? "" : ", ") + fmt::format("{:.6g}", v);
    t.rows.push_back({s.name, s.source, a, fmt::format("{:.3e}", s.err.max_abs), fmt::format("{:.4f}", s.err.at_abs),
                      fmt::format("{:.4f} %", 100 * s.err.max_rel),
                      s.claimed_abs ? fmt::format("{:.1e}", *s.claimed_abs) : "-",
                      s.claimed_rel ? fmt::format("{:.3f} %", 100 * *s.claimed_rel) : "-"});
  }
  return {t};
}

} // namespace hwsim::schematics
