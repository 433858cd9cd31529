// h(r) netlists: the Horner chain, the centre-normal device, and the
// schematic `h`.
#include "blocks/figures/ch2/h_block.hpp"

#include "blocks/figures/formats.hpp"

#include <cmath>
#include <fmt/format.h>

namespace hwsim::schematics {

namespace quad {
int frac_bits(const Params& p) {
  auto it = p.values.find("frac_bits");
  if (it == p.values.end()) return 16;
  try {
    std::size_t used = 0;
    const int f = std::stoi(it->second, &used);
    if (used != it->second.size() || f < 4 || f > 30) throw std::invalid_argument("");
    return f;
  } catch (...) {
    throw InputError(fmt::format("frac_bits must be a whole number from 4 to 30, not '{}'", it->second));
  }
}
} // namespace quad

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

std::string h_set_param(const Params& p) {
  auto it = p.values.find("coeffs");
  return it == p.values.end() ? "thesis-3" : it->second;
}

// ---- HPoly ----

HPoly::HPoly(Module& parent, std::string name, const Signal& clk, const Signal& r, const std::vector<double>& a,
             Format fw)
    : Module(parent, std::move(name)), zero(*this, "ZERO", Format::bit(), 0), one(*this, "ONE", Format::bit(), 1) {
  if (a.size() < 2) throw std::invalid_argument("HPoly: a polynomial of degree 1 or more");
  const std::size_t d = a.size() - 1;
  for (std::size_t k = 0; k <= d; ++k) {
    // A coefficient outside the word would be a design error, not an input error.
    c.push_back(std::make_unique<blocks::Constant>(*this, fmt::format("C{}", k), fw,
                                                   blocks::Constant::bits_for(fw, a[k])));
  }
  // Horner: v_d = a_d; v_k = v_{k+1}·r + a_k. Stage j (1…d) forms v_{d−j}.
  const Signal* v = &c[d]->y;
  for (std::size_t j = 1; j <= d; ++j) {
    mul.push_back(std::make_unique<blocks::Multiplier>(*this, fmt::format("MUL{}", j), fw, r.format(), fw,
                                                       Quant::round_half_even, Overflow::saturate));
    auto& m = *mul.back();
    m.clk(clk);
    m.a(*v);
    m.b(r);
    sm.push_back(std::make_unique<blocks::Adder>(*this, fmt::format("Sm{}", j), fw, Overflow::saturate));
    auto& s = *sm.back();
    s.a(m.p);
    s.b(c[d - j]->y);
    s.cin(zero.y);
    s.sub(zero.y);
    v = &s.sum;
  }
}

// ---- CentreNormal ----

namespace {
// Formats of the centre-normal device, from the inputs' format s2.F and X.
Format word_of(int int_bits, int frac) { return Format::s(int_bits + frac, frac); }
} // namespace

CentreNormal::CentreNormal(Module& parent, std::string name, const Signal& clk, std::array<const Signal*, 3> nl,
                           std::array<const Signal*, 3> np, const std::vector<double>& a, int inner_frac)
    : Module(parent, std::move(name)), zero(*this, "ZERO", Format::bit(), 0), one(*this, "ONE", Format::bit(), 1),
      // Products of unit components are in [−1, 1]: s2.X holds them and their
      // rounding; saturation only matters for non-unit inputs.
      mul1(*this, "MUL1", nl[0]->format(), np[0]->format(), word_of(2, inner_frac), Quant::round_half_even,
           Overflow::saturate),
      mul2(*this, "MUL2", nl[1]->format(), np[1]->format(), word_of(2, inner_frac), Quant::round_half_even,
           Overflow::saturate),
      mul3(*this, "MUL3", nl[2]->format(), np[2]->format(), word_of(2, inner_frac), Quant::round_half_even,
           Overflow::saturate),
      sm(*this, "Sm", word_of(2, inner_frac), 3, word_of(2, inner_frac), Overflow::saturate),
      // h ∈ [0.5, 0.71] on the domain; s3.X leaves room for the polynomial
      // extrapolated to r < 0 (≤ 1.3 at r = −1) before it saturates.
      h(*this, "H", clk, sm.sum, a, word_of(3, inner_frac)),
      // |N_l,i + N_p,i| ≤ 2: s3.F holds the sum exactly.
      smx(*this, "SmX", nl[0]->format(), np[0]->format(), word_of(3, nl[0]->format().frac)),
      smy(*this, "SmY", nl[1]->format(), np[1]->format(), word_of(3, nl[1]->format().frac)),
      smz(*this, "SmZ", nl[2]->format(), np[2]->format(), word_of(3, nl[2]->format().frac)) {
  blocks::Multiplier* m[3] = {&mul1, &mul2, &mul3};
  blocks::Adder* s[3] = {&smx, &smy, &smz};
  const char* names[3] = {"MULX", "MULY", "MULZ"};
  for (int i = 0; i < 3; ++i) {
    m[i]->clk(clk);
    m[i]->a(*nl[static_cast<std::size_t>(i)]);
    m[i]->b(*np[static_cast<std::size_t>(i)]);
    sm.in(static_cast<unsigned>(i))(m[i]->p);
    s[i]->a(*nl[static_cast<std::size_t>(i)]);
    s[i]->b(*np[static_cast<std::size_t>(i)]);
    s[i]->cin(zero.y);
    s[i]->sub(zero.y);
    // |N_c,i| ≤ 1 for unit inputs; s2.X, rounded half-even, saturating.
    auto& mc = mulc[static_cast<std::size_t>(i)];
    mc = std::make_unique<blocks::Multiplier>(*this, names[i], h.h().format(), s[i]->sum.format(),
                                              word_of(2, inner_frac), Quant::round_half_even, Overflow::saturate);
    mc->clk(clk);
    mc->a(h.h());
    mc->b(s[i]->sum);
  }
}

// ---- the schematic `h` ----

const Info& HBlock::static_info() {
  static const Info i{"h", "§2.2 (no figure)",
                      "h(r) = 1/sqrt(2(1 + r)), the centre-normal scale, by a Horner chain"};
  return i;
}

HBlock::HBlock(Simulator& sim, const Params& p)
    : Schematic(sim, "h"), set_(h_coefficient_set(h_set_param(p))), frac_(quad::frac_bits(p)),
      r(*this, "r", formats::unit(frac_)),
      h(*this, "H", clk, r, set_.a, Format::s(3 + frac_ + quad::kGuardBits, frac_ + quad::kGuardBits)) {
  check_params(p, {"coeffs", "frac_bits"}, "h");
  r.set_external();
}

std::vector<PortSpec> HBlock::ports() const {
  return {
      {"r", true, Shape::scalar, r.format(), "r = N_l·N_p = cos ψ", 0, 1, "[0, 1] (spans up to 90°)", {0.5}},
      {"h", false, Shape::scalar, h.h().format(),
       fmt::format("h(r) ≈ 1/sqrt(2(1 + r)) (H.Sm{}.sum)", h.degree()), 0, 0, "", {}},
  };
}

std::map<std::string, std::string> HBlock::parameters() const {
  return {{"coeffs", set_.name}, {"frac_bits", std::to_string(frac_)}};
}

std::pair<std::string, std::vector<std::string>> HBlock::sweep_variants() const { return {"coeffs", h_sweep_sets()}; }

void HBlock::load(const Values& in) { put(r, "r", get(in, "r", 1)[0]); }

Values HBlock::outputs() const { return {{"h", {h.h().to_double()}}}; }

// The exact value; NaN at r ≤ −1, where h does not exist (run has warned).
Values HBlock::reference(const Values& in) const { return {{"h", {approx::h_of_r(in.at("r").at(0))}}}; }

std::vector<Table> HBlock::sweep_analysis(std::size_t) {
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

std::unique_ptr<Schematic> make_h(Simulator& sim, const Params& p) { return std::make_unique<HBlock>(sim, p); }

} // namespace hwsim::schematics
