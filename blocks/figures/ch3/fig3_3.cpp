// Fig. 3.3 netlist and its coefficient sets. For x < 0 the scheme uses
// arccos x = π − arccos(−x) = (π − C) − A x² + B x: the coefficient PROMs hold
// π − C in their upper half (addressed by the sign), and the microprogram
// branches on Xneg to subtract A x² instead of adding it. No extra adder.
#include "blocks/figures/ch3/fig3_3.hpp"

#include "blocks/figures/formats.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hwsim::figures {

namespace {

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

Fig3_3::Fig3_3(Simulator& sim, std::string name, const Config& c)
    : Device(sim, std::move(name)), rows_(c.rows), cf_(coeff_format(rows_, c.frac)),
      x(*this, "x", formats::unit(c.frac)), zero(*this, "ZERO", Format::bit(), 0), one(*this, "ONE", Format::bit(), 1),
      cmp(*this, "Cmp", x.format(), boundaries(rows_, x.format())),
      ka(*this, "KA", cmp.code.format(), cf_, table(rows_, cf_, 0)),
      kb(*this, "KB", cmp.code.format(), cf_, table(rows_, cf_, 1)),
      kc(*this, "KC", cmp.code.format(), cf_, table(rows_, cf_, 2)), ct2(*this, "CT2", 2), ms(*this, "MS", cf_, 4),
      mul(*this, "MUL", cf_, x.format(), cf_, Quant::round_half_even, Overflow::saturate), rg(*this, "RG", cf_),
      psm(*this, "PSm", cf_), seq(*this, "SEQ", c.program) {
  x.set_external();
  cmp.x(x);
  // clang-format off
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
  seq.clk(clk); seq.start(start()); seq.status("Xneg")(cmp.neg);
  // clang-format on
}

} // namespace hwsim::figures
