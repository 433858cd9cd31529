// Fig. 3.3 netlist and its coefficient sets. For x < 0 the scheme uses
// arccos x = π − arccos(−x) = (π − C) − A x² + B x: the coefficient PROMs hold
// π − C in their upper half (addressed by the sign), and the microprogram
// branches on Xneg to subtract A x² instead of adding it. No extra adder.
#include "blocks/figures/ch3/fig3_3.hpp"

#include "blocks/figures/formats.hpp"
#include "microcode/assembler.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace hwsim::schematics {

namespace {

int frac_of(const Params& p) {
  auto it = p.values.find("frac_bits");
  if (it == p.values.end()) return 16;
  try {
    std::size_t used = 0;
    int f = std::stoi(it->second, &used);
    if (used != it->second.size() || f < 6 || f > 28) throw std::invalid_argument("");
    return f;
  } catch (...) {
    throw InputError(fmt::format("frac_bits must be a whole number from 6 to 28, not '{}'", it->second));
  }
}

std::string set_of(const Params& p) {
  auto it = p.values.find("coeffs");
  const std::string s = it == p.values.end() ? "thesis" : it->second;
  if (s != "thesis" && s != "fitted")
    throw InputError(fmt::format("coeffs must be 'thesis' or 'fitted', not '{}'", s));
  return s;
}

microcode::Program program_of(const Params& p) {
  if (p.microcode_text.empty())
    return microcode::assemble(microcode::builtin("fig3_3"), "builtin:microcode/fig3_3.uc",
                               Fig3_3::control_fields(), Fig3_3::status_inputs());
  return microcode::assemble(p.microcode_text, p.microcode_file, Fig3_3::control_fields(), Fig3_3::status_inputs());
}

std::vector<std::uint64_t> table(const std::vector<Fig3_3::Row>& rows, Format f, int which) {
  // Address = neg·8 + interval: words 0–4 for x ≥ 0, 8–12 for x < 0.
  std::vector<std::uint64_t> w(16, 0);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const double pos = which == 0 ? r.a : which == 1 ? r.b : r.c;
    const double neg = which == 2 ? std::numbers::pi - r.c : pos;
    w[i] = from_double(pos, f).bits;
    w[8 + i] = from_double(neg, f).bits;
  }
  return w;
}

// The coefficient and accumulator word: the unit's fraction bits and enough
// integer bits for the largest coefficient with one bit of headroom, since a
// partial sum C + A·x² can reach |C| + |A| (Table 3.1's last row: 74.5 → s9.F).
Format coeff_format(const std::vector<Fig3_3::Row>& rows, int frac) {
  double m = std::numbers::pi;
  for (const auto& r : rows) m = std::max({m, std::fabs(r.a), std::fabs(r.b), std::fabs(r.c)});
  const int int_bits = 2 + static_cast<int>(std::ceil(std::log2(m)));
  return Format::s(int_bits + frac, frac);
}

std::vector<i128> boundaries(const std::vector<Fig3_3::Row>& rows, Format f) {
  std::vector<i128> b;
  for (std::size_t i = 1; i < rows.size(); ++i) b.push_back(f.raw(from_double(rows[i].lo, f).bits));
  return b;
}

} // namespace

const Info& Fig3_3::static_info() {
  static const Info i{"fig3_3", "Fig. 3.3", "arccos x by a piecewise quadratic (Table 3.1), microcoded"};
  return i;
}

std::vector<microcode::ControlField> Fig3_3::control_fields() {
  return {
      {"CT2.inc", 1, "count CT2 up (steps MS to the next channel)"},
      {"CT2.clr", 1, "clear CT2 (MS back to C)"},
      {"RG.en", 1, "load RG from MUL"},
      {"PSm.load", 1, "load PSm from MS (C, bypassing the multiplier)"},
      {"PSm.en", 1, "accumulate MUL into PSm"},
      {"PSm.sub", 1, "PSm subtracts (inverted addend, carry-in 1)"},
  };
}

std::vector<microcode::StatusInput> Fig3_3::status_inputs() { return {{"Xneg", "x < 0 (Cmp.neg)"}}; }

std::vector<Fig3_3::Row> Fig3_3::coefficient_rows(const std::string& set) {
  std::vector<Row> rows;
  if (set == "thesis") {
    // Table 3.1 as printed, read in the order that fits arccos best
    // (analyse_table31: a0 + a1 x + a2 x², i.e. C, B, A in print order).
    for (const auto& an : approx::analyse_table31()) {
      const auto& o = an.orders[an.best];
      rows.push_back({an.row.lo, an.row.hi, o.a[2], o.a[1], o.a[0]});
    }
  } else {
    for (const auto& s : approx::fitted_arccos_rows()) rows.push_back({s.lo, s.hi, s.a[2], s.a[1], s.a[0]});
  }
  return rows;
}

Fig3_3::Fig3_3(Simulator& sim, const Params& p)
    : Schematic(sim, "fig3_3"), set_(set_of(p)), rows_(coefficient_rows(set_)), frac_(frac_of(p)),
      cf_(coeff_format(rows_, frac_)), x(*this, "x", formats::unit(frac_)), zero(*this, "ZERO", Format::bit(), 0),
      one(*this, "ONE", Format::bit(), 1),
      cmp(*this, "Cmp", x.format(), boundaries(rows_, x.format())),
      ka(*this, "KA", cmp.code.format(), cf_, table(rows_, cf_, 0)),
      kb(*this, "KB", cmp.code.format(), cf_, table(rows_, cf_, 1)),
      kc(*this, "KC", cmp.code.format(), cf_, table(rows_, cf_, 2)),
      ct2(*this, "CT2", 2), ms(*this, "MS", cf_, 4),
      mul(*this, "MUL", cf_, x.format(), cf_, Quant::round_half_even,
          Overflow::saturate),
      rg(*this, "RG", cf_), psm(*this, "PSm", cf_),
      seq(*this, "SEQ", program_of(p)) {
  check_params(p, {"coeffs", "frac_bits"}, "fig3_3");
  x.set_external();
  cmp.x(x);
  ka.addr(cmp.code); kb.addr(cmp.code); kc.addr(cmp.code);
  // MS channels in CT2 order: C, A, RG, B.
  ms.in(0)(kc.data); ms.in(1)(ka.data); ms.in(2)(rg.q); ms.in(3)(kb.data);
  ms.sel(ct2.q);
  mul.a(ms.y); mul.b(x); mul.clk(clk);
  rg.clk(clk); rg.d(mul.p); rg.en(seq.control("RG.en")); rg.clr(zero.y);
  psm.clk(clk); psm.d(mul.p); psm.ld(ms.y);
  psm.load(seq.control("PSm.load")); psm.en(seq.control("PSm.en")); psm.sub(seq.control("PSm.sub"));
  psm.clr(zero.y);
  ct2.clk(clk); ct2.ld(ct2.q); ct2.load(zero.y); ct2.up(one.y);
  ct2.en(seq.control("CT2.inc")); ct2.clr(seq.control("CT2.clr"));
  seq.clk(clk); seq.start(start); seq.status("Xneg")(cmp.neg);
}

std::vector<PortSpec> Fig3_3::ports() const {
  return {
      {"x", true, Shape::scalar, x.format(), "argument", -1, 1, "[−1, 1]", {0.3}},
      {"y", false, Shape::scalar, psm.q.format(), "arccos x in radians (PSm.q)", 0, 0, "", {}},
  };
}

std::map<std::string, std::string> Fig3_3::parameters() const {
  return {{"coeffs", set_}, {"frac_bits", std::to_string(frac_)}};
}

void Fig3_3::load(const Values& in) { put(x, "x", get(in, "x", 1)[0]); }

Values Fig3_3::outputs() const { return {{"y", {psm.q.to_double()}}}; }

Values Fig3_3::reference(const Values& in) const { return {{"y", {std::acos(in.at("x")[0])}}}; }

std::unique_ptr<Schematic> make_fig3_3(Simulator& sim, const Params& p) { return std::make_unique<Fig3_3>(sim, p); }

} // namespace hwsim::schematics
