// Figs. 3.6 and 3.7 and Lyon's k = 4, 8: the netlist of the family
// W = max(0, 1 − a(n)(1 − cos γ))^k, and the choices the thesis leaves open.
//
// The clamp (deviation from the figure). As printed, the PROM holds
// "boundary values of the distribution function" and CMP compares them with
// the computed W. That cannot work: beyond cos γ = 1 − 1/a the parabola rises
// again, so W alone does not tell inside from outside. Built instead, the
// evident intent: the PROM, addressed by n from RG2, holds the boundary
// 1 − 1/a(n) (1 − 2/n; Fig. 3.7: 1 − 16/(7n)) and CMP compares cos γ from
// RG1 with it. The word stored is the largest cos γ word strictly below the
// boundary, so CMP's "greater than" output is exactly cos γ ≥ 1 − 1/a(n) and
// drives BK without an inverter.
//
// Is the PROM needed at all? No. MUL1 truncates (rounds toward −∞), and ⌊p⌋ ≥
// −1 ⟺ p ≥ −1 for the exact product p = a(n)(cos γ − 1) since −1 is a word;
// saturation at −2 keeps the order, Sm1 and Sm2 are exact. So Sm2's sign bit
// is 1 exactly when t = a(n)(cos γ − 1) + 1 < 0, for every n and every cos γ
// word in [−1, 1], the boundary words included: the same test as CMP, bit for
// bit (tests/blocks/ch3_specular_test.cpp checks it at every n, one and two LSBs on
// each side of each boundary, and exhaustively at F = 6). clamp=sign builds
// that: no PROM, no CMP, BK a 2:1 selector onto zero driven by the sign bit.
// The figure's PROM + CMP stays the default for Figs. 3.6/3.7; Lyon's models
// default to the sign.
//
// The colour products. The figure lists MUL1–MUL4: two for the formula
// (MUL1, MUL2) leave two for three colour products. Built: a fifth, MUL5, so
// W·R, W·G, W·B are formed in the same clock and the block keeps pace with
// the cos γ block (Fig. 3.2), which delivers one cos γ a clock. Sharing
// MUL4 between G and B instead would save one 18×17 multiplier at the price
// of a 2:1 multiplexer, an output register and half the throughput.
//
// Clocking (not given in the thesis). RG1–RG5 are the only registers: loaded
// on the start clock (microcode/specular_load.uc), the datapath after them is
// combinational and the result is there after one clock. Streamed, the block
// takes one pixel a clock; its critical path is Sm1 → MUL1 → Sm2 → MUL2
// (→ MUL6 → MUL7 for Lyon) → BK → MUL3…MUL5. A faster clock would put a
// register after MUL2 (latency 2, throughput unchanged).
//
// Formats (F = frac_bits, default 16). cos γ − 1, a·(cos γ − 1) and t are
// s2.F: t ∈ [−1, 1] once MUL1 saturates at −2 (any t < −1 is clamped anyway);
// a(n) is exact in the wired-shift formats (n/2 u8.1, 7n/16 u7.4); W and the
// squares are u1.F rounded to nearest even (t² ∈ [0, 1]).
#include "blocks/figures/ch3/fig3_6.hpp"

#include <cmath>

namespace hwsim::figures {

namespace {

Format coefficient_format(Fig3_6::Variant v, int nb) {
  switch (v) {
  case Fig3_6::Variant::fig3_6: return Format{nb, 1, false};     // n/2
  case Fig3_6::Variant::fig3_7: return Format{nb + 3, 4, false}; // 7n/16 < 2^(nb−1)
  case Fig3_6::Variant::lyon4: return Format{nb, 2, false};      // n/4
  case Fig3_6::Variant::lyon8: return Format{nb, 3, false};      // n/8
  }
  return {};
}

const char* shift_name(Fig3_6::Variant v) {
  switch (v) {
  case Fig3_6::Variant::lyon4: return "N4";
  case Fig3_6::Variant::lyon8: return "N8";
  default: return "N2";
  }
}

int shift_of(Fig3_6::Variant v) { return v == Fig3_6::Variant::lyon4 ? -2 : v == Fig3_6::Variant::lyon8 ? -3 : -1; }

std::vector<std::uint64_t> boundary_words(Fig3_6::Lobe l, int nb, Format fc) {
  std::vector<std::uint64_t> w(std::size_t{1} << nb);
  for (std::size_t n = 0; n < w.size(); ++n)
    w[n] = fc.bits_of(Fig3_6::boundary_below(l, static_cast<unsigned>(n), fc.frac));
  return w;
}

} // namespace

Fig3_6::Lobe Fig3_6::lobe_of(Variant v) {
  switch (v) {
  case Variant::fig3_6: return {2, 1, 2};
  case Variant::fig3_7: return {2, 7, 16};
  case Variant::lyon4: return {4, 1, 4};
  case Variant::lyon8: return {8, 1, 8};
  }
  return {2, 1, 2};
}

i128 Fig3_6::boundary_below(Lobe l, unsigned n, int frac) {
  const Format fc = Format::s(2 + frac, frac);
  if (n == 0) return fc.raw_min(); // a = 0: t = 1 for every cos γ
  // 1 − den/(num·n) in units of 2^−F; the smallest word at or above it is
  // 2^F − ⌊2^F·den/(num·n)⌋ (exact integers), and one below that is stored.
  const i128 one = i128{1} << frac;
  const i128 below = one - (one * l.den) / (i128{l.num} * n) - 1;
  return below < fc.raw_min() ? fc.raw_min() : below;
}

template <class Place> Fig3_6::Fig3_6(Place& place, std::string name, const Signal* clk_in, const Config& c)
    : SpecularModel(place, std::move(name), clk_in, c.frac, c.n_bits, Format::u(1 + c.frac, c.frac)),
      variant_(c.variant), lobe_(lobe_of(c.variant)), rg1(*this, "RG1", cos_gamma.format()),
      rg2(*this, "RG2", n.format()),
      k1(*this, "K1", cos_gamma.format(), blocks::Constant::bits_for(cos_gamma.format(), 1.0)),
      sm1(*this, "Sm1", cos_gamma.format(), Overflow::saturate),
      nsh(*this, shift_name(c.variant), n.format(), shift_of(c.variant),
          c.variant == Variant::fig3_7 ? Format{n_bits() + 3, 4, false} : coefficient_format(c.variant, n_bits())),
      mul1(*this, "MUL1", cos_gamma.format(), coefficient_format(c.variant, n_bits()), cos_gamma.format(),
           Quant::truncate, Overflow::saturate),
      sm2(*this, "Sm2", cos_gamma.format(), Overflow::saturate),
      mul2(*this, "MUL2", cos_gamma.format(), cos_gamma.format(), Format::u(1 + c.frac, c.frac), Quant::round_half_even,
           Overflow::saturate),
      seq(*this, "SEQ", c.program) {
  const Variant v = c.variant;
  const int nb = n_bits();
  const Format fc = cos_gamma.format(), fw = mul2.p.format();
  const Signal& load = load_stage(seq, rg1, rg2);

  // Sm1 = RG1 − 1: the hardware's subtraction, inverted addend and carry-in 1.
  // clang-format off
  sm1.a(rg1.q); sm1.b(k1.y); sm1.subtracts(one.y);

  // a(n) by wiring; Fig. 3.7's 7n/16 = n/2 − n/16 needs the one extra adder
  // (labelled Sm1 in the thesis's own drawing of that sub-block; Sm3 here,
  // beside Fig. 3.6's Sm1 and Sm2).
  nsh.x(rg2.q);
  const Signal* a = &nsh.y;
  if (v == Variant::fig3_7) {
    n16 = std::make_unique<blocks::WiredShift>(*this, "N16", n.format(), -4);
    n16->x(rg2.q);
    sm3 = std::make_unique<blocks::Adder>(*this, "Sm3", nsh.y.format(), n16->y.format(), coefficient_format(v, nb));
    sm3->a(nsh.y); sm3->b(n16->y); sm3->subtracts(one.y);
    a = &sm3->sum;
  }
  mul1.a(sm1.sum); mul1.b(*a); mul1.clk(clk);
  sm2.a(mul1.p); sm2.b(k1.y); sm2.adds(zero.y);
  mul2.a(sm2.sum); mul2.b(sm2.sum); mul2.clk(clk);

  // Lyon's higher powers: square again (t⁴, t⁸).
  const Signal* w = &mul2.p;
  if (lobe_.k >= 4) {
    mul6 = std::make_unique<blocks::Multiplier>(*this, "MUL6", fw, fw, fw, Quant::round_half_even, Overflow::saturate);
    mul6->a(mul2.p); mul6->b(mul2.p); mul6->clk(clk);
    w = &mul6->p;
  }
  if (lobe_.k >= 8) {
    mul7 = std::make_unique<blocks::Multiplier>(*this, "MUL7", fw, fw, fw, Quant::round_half_even, Overflow::saturate);
    mul7->a(mul6->p); mul7->b(mul6->p); mul7->clk(clk);
    w = &mul7->p;
  }

  if (c.prom_clamp) {
    prom = std::make_unique<blocks::Prom>(*this, "PROM", n.format(), fc, boundary_words(lobe_, nb, fc));
    prom->addr(rg2.q);
    cmp = std::make_unique<blocks::Comparator>(*this, "CMP", fc);
    cmp->a(rg1.q); cmp->b(prom->data);
    bk = std::make_unique<blocks::KeyBlock>(*this, "BK", fw);
    bk->d(*w); bk->open(cmp->gt);
    w = &bk->y;
  } else {
    w0 = std::make_unique<blocks::Constant>(*this, "W0", fw, 0);
    bk_sign = std::make_unique<blocks::Multiplexer>(*this, "BK", fw, 2);
    bk_sign->in(0)(*w); bk_sign->in(1)(w0->y); bk_sign->sel(sm2.sign);
    // clang-format on
    w = &bk_sign->y;
  }
  colour_stage(*w, load);
}

template Fig3_6::Fig3_6(Simulator&, std::string, const Signal*, const Config&);
template Fig3_6::Fig3_6(Module&, std::string, const Signal*, const Config&);

} // namespace hwsim::figures
