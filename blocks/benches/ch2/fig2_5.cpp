// Fig. 2.5's bench.
#include "blocks/benches/ch2/fig2_5.hpp"

#include "blocks/benches/ch2/norm_common.hpp"

#include <fmt/format.h>
#include <numbers>

namespace hwsim::schematics {

const approx::CoeffSet& inv_sqrt_set(ParamReader& r) {
  std::vector<std::string> names;
  for (const auto& s : normc::inv_sqrt_sets()) names.push_back(s.name);
  const std::string name = r.choice("coeffs", names, "thesis-2");
  for (const auto& s : normc::inv_sqrt_sets())
    if (s.name == name) return s;
  throw std::logic_error("inv_sqrt_set: " + name);
}

std::vector<Pin> Fig2_5Bench::pins() const {
  const double lo = cfg_.wide ? 0.0 : std::numbers::sqrt2;
  return {
      input("z", {&dev.z}, "z = 2·(N_a·N_b) = 2 cos ψ of the pair", lo, 2.0,
            cfg_.wide ? "[0, 2] (pair angles up to 90°)" : "[√2, 2] (pair angles up to 45°)", {1.7}),
      output("y", {&dev.poly.y()}, "≈ 1/sqrt(2 + z) (POLY.Sm3.sum)"),
  };
}

namespace {
// The earlier set with the same coefficients as `s` (the printed sets are
// the Chebyshev and minimax fits rounded to 1e−3), or nullptr.
const approx::CoeffSet* same_as_earlier(const approx::CoeffSet& s) {
  for (const auto& e : normc::inv_sqrt_sets()) {
    if (&e == &s) return nullptr;
    if (e.a == s.a) return &e;
  }
  return nullptr;
}
} // namespace

std::pair<std::string, std::vector<std::string>> Fig2_5Bench::sweep_variants() const {
  // Every distinct set once: a fit that rounds to a printed set is that set.
  std::vector<std::string> names;
  for (const auto& s : normc::inv_sqrt_sets())
    if (!same_as_earlier(s)) names.push_back(s.name);
  return {"coeffs", names};
}

Values Fig2_5Bench::reference(const Values& in) const { return {{"y", {approx::inv_sqrt_2pz(in.at("z").at(0))}}}; }

std::vector<Table> Fig2_5Bench::sweep_analysis(std::size_t) {
  // The sets in double beside the thesis's claims (the hardware rows above
  // add the datapath's rounding to these).
  Table t;
  t.title = "1/sqrt(2+z) coefficient sets on [√2, 2], in double (100001 points): claimed and measured";
  t.columns = {"set", "source", "a0", "a1", "a2", "claimed abs", "max abs", "claimed rel", "max rel"};
  for (const auto& s : normc::inv_sqrt_sets()) {
    auto coef = [&](std::size_t j) { return j < s.a.size() ? fmt::format("{:.9g}", s.a[j]) : std::string("-"); };
    const approx::CoeffSet* same = same_as_earlier(s);
    t.rows.push_back({s.name, same ? s.source + " (= " + same->name + ")" : s.source, coef(0), coef(1), coef(2),
                      s.claimed_abs ? fmt::format("{:.1e}", *s.claimed_abs) : "-", fmt::format("{:.3e}", s.err.max_abs),
                      s.claimed_rel ? fmt::format("{:.3f} %", *s.claimed_rel * 100) : "-",
                      fmt::format("{:.4f} %", s.err.max_rel * 100)});
  }
  std::vector<Table> out{t};
  if (cfg_.wide) {
    Table w;
    w.title = "domain=wide: pieces below √2 (fitted here, minimax relative), in double";
    w.columns = {"z from", "to", "a0", "a1", "a2", "max abs", "max rel"};
    for (const auto& pc : dev.poly.piece_list()) {
      const auto e = approx::measure(approx::inv_sqrt_2pz, pc.a, pc.lo, pc.hi);
      auto coef = [&](std::size_t j) { return j < pc.a.size() ? fmt::format("{:.9g}", pc.a[j]) : std::string("-"); };
      w.rows.push_back({fmt::format("{:.4f}", pc.lo), fmt::format("{:.4f}", pc.hi), coef(0), coef(1), coef(2),
                        fmt::format("{:.3e}", e.max_abs), fmt::format("{:.4f} %", e.max_rel * 100)});
    }
    out.push_back(w);
  }
  return out;
}

} // namespace hwsim::schematics
