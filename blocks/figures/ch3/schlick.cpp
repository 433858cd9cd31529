// Schlick's model: the netlist, and how its division is done and what it costs.
//
// d = n(1 − c) + c lies in [1, n] for c ∈ [0, 1], n ≥ 1 (d = 1 exactly when
// n = 1 or c = 1), so W = c/d ≤ 1. A reciprocal over two decades needs
// normalising: CMP (n_bits + 1 comparators of d against the wired 2, 4, …,
// 2^(n_bits+1)) gives e = ⌊log2 d⌋ as a priority code; MSD, a multiplexer of
// wired shifts, gives m = d·2^−e ∈ [1, 2) (truncated to F fraction bits: a
// relative error < 2^−F, only when e ≥ 1, where W ≤ 1/2); the top k fraction
// bits of m address the PROM of seeds r0 = 1/midpoint of each interval
// (|1 − m·r0| ≤ 2^−(k+1)); one Newton step r1 = r0(2 − m·r0) squares the
// relative error (1 − m·r1 = (1 − m·r0)² ≥ 0, so r1 ≤ 1/m: a one-sided bias of
// at most ~1.3·2^−(2k+2) with the seed rounded to k + 4 bits); MSR shifts r1
// back by 2^−e by wiring (exactly, into a word with n_bits + 1 more fraction
// bits) and MUL2 forms c·(1/d), rounded once to W's u1.F.
//
// Cost at the defaults (F = 16, k = ⌈F/2⌉ = 8, n_bits = 8): four multipliers
// for W (MUL1 n·(1 − c), MUL6 and MUL7 the Newton step, MUL2 c·(1/d)) beside
// the colour stage's three, three adders, 9 comparators against constants,
// two 10-channel multiplexers, a 256 × 12-bit PROM (3 kbit). Without the
// Newton step (newton=0) the seed alone must be good to 2^−(F+1): k = 16, a
// 65 536 × 17-bit PROM (1.1 Mbit) in place of two multipliers and an adder.
// A restoring divider (one subtractor, F + 1 clocks a pixel) would be the
// smallest and the slowest; it does not keep the one-pixel-a-clock pace the
// other specular blocks here keep.
//
// Error budget against the formula at the input words (reference=model), in
// LSBs of W (2^−F): MUL2's rounding ½; the reciprocal's relative error — the
// Newton residual ~0.32 at k = 8 plus MUL6/MUL7's rounding at F + 2 bits
// (≤ ½ + ½ of 2^−(F+2) each, relative) — times W ≤ 1; m's truncation < 2^−F
// relative times W ≤ 2^−e ≤ ½: in all ≤ 1.5 LSB (tests/blocks/ch3_specular_test.cpp).
#include "blocks/figures/ch3/schlick.hpp"

#include <cmath>
#include <fmt/format.h>

namespace hwsim::figures {

namespace {

Format d_format(int nb, int f) { return Format::u(nb + 2 + f, f); } // d < 2^(nb+2) even for c down to −2
Format m_format(int f) { return Format::u(1 + f, f); }
int r_frac(bool newton, int f) { return newton ? f + 2 : f + 1; }
Format seed_format(bool newton, int k, int f) { return newton ? Format::u(k + 4, k + 4) : Format::u(f + 1, f + 1); }
Format shifted_r_format(bool newton, int nb, int f) {
  const int fr = r_frac(newton, f) + nb + 1; // e ≤ nb + 1
  return Format::u(fr, fr);
}

std::vector<i128> powers_of_two(int nb, int f) {
  std::vector<i128> b;
  for (int j = 1; j <= nb + 1; ++j) b.push_back(i128{1} << (j + f));
  return b;
}

std::vector<std::uint64_t> seeds(bool newton, int k, int f) {
  const Format sf = seed_format(newton, k, f);
  std::vector<std::uint64_t> w(std::size_t{1} << k);
  for (std::size_t j = 0; j < w.size(); ++j)
    w[j] = from_double(Schlick::seed(static_cast<unsigned>(j), k), sf, Quant::round_half_even, Overflow::saturate).bits;
  return w;
}

} // namespace

double Schlick::seed(unsigned j, int k) { return 2.0 / (2.0 + std::ldexp(2.0 * j + 1, -k)); }

int Schlick::default_recip_bits(bool newton, int f) { return newton ? (f + 1) / 2 : std::min(f + 1, 16); }

template <class Place> Schlick::Schlick(Place& place, std::string name, const Signal* clk_in, const Config& c)
    : SpecularModel(place, std::move(name), clk_in, c.frac, c.n_bits, Format::u(1 + c.frac, c.frac)), newton_(c.newton),
      k_(c.recip_bits), rg1(*this, "RG1", cos_gamma.format()), rg2(*this, "RG2", n.format()),
      k1(*this, "K1", cos_gamma.format(), blocks::Constant::bits_for(cos_gamma.format(), 1.0)),
      sm1(*this, "Sm1", cos_gamma.format(), cos_gamma.format(), Format::u(2 + c.frac, c.frac), Overflow::saturate),
      mul1(*this, "MUL1", n.format(), sm1.sum.format(), d_format(c.n_bits, c.frac), Quant::truncate,
           Overflow::saturate),
      sm2(*this, "Sm2", mul1.p.format(), cos_gamma.format(), d_format(c.n_bits, c.frac), Overflow::saturate),
      cmp(*this, "CMP", d_format(c.n_bits, c.frac), powers_of_two(c.n_bits, c.frac)),
      esel(*this, "E", cmp.code.format(), 0, Format::u(cmp.code.format().width - 1, 0)),
      msd(*this, "MSD", m_format(c.frac), static_cast<unsigned>(c.n_bits + 2)),
      adr(*this, "ADR", m_format(c.frac), k_, Format::u(k_, 0)),
      prom(*this, "PROM", Format::u(k_, 0), seed_format(newton_, k_, c.frac), seeds(newton_, k_, c.frac)),
      msr(*this, "MSR", shifted_r_format(newton_, c.n_bits, c.frac), static_cast<unsigned>(c.n_bits + 2)),
      mul2(*this, "MUL2", cos_gamma.format(), shifted_r_format(newton_, c.n_bits, c.frac),
           Format::u(1 + c.frac, c.frac), Quant::round_half_even, Overflow::saturate),
      seq(*this, "SEQ", c.program) {
  const int f = c.frac, nb = c.n_bits;
  const Signal& load = load_stage(seq, rg1, rg2);

  // clang-format off
  sm1.a(k1.y); sm1.b(rg1.q); sm1.subtracts(one.y); // 1 − c
  mul1.a(rg2.q); mul1.b(sm1.sum); mul1.clk(clk);             // n(1 − c): integer × word, exact
  sm2.a(mul1.p); sm2.b(rg1.q); sm2.adds(zero.y);
  // clang-format on

  // Normalise: e from CMP's code, m = d·2^−e through MSD's wired shifts.
  cmp.x(sm2.sum);
  esel.x(cmp.code);
  msd.sel(esel.y);
  for (int e = 0; e <= nb + 1; ++e) {
    shd.push_back(
        std::make_unique<blocks::WiredShift>(*this, fmt::format("SHD{}", e), sm2.sum.format(), -e, m_format(f)));
    shd.back()->x(sm2.sum);
    msd.in(static_cast<unsigned>(e))(shd.back()->y);
  }
  adr.x(msd.y);
  prom.addr(adr.y);

  const Signal* r = &prom.data;
  if (newton_) {
    const int g = f + 2;
    mul6 = std::make_unique<blocks::Multiplier>(*this, "MUL6", m_format(f), prom.data.format(), Format::u(1 + g, g),
                                                Quant::round_half_even, Overflow::saturate);
    // clang-format off
    mul6->a(msd.y); mul6->b(prom.data); mul6->clk(clk);
    k2 = std::make_unique<blocks::Constant>(*this, "K2", Format::u(2 + g, g), blocks::Constant::bits_for(Format::u(2 + g, g), 2.0));
    sm3 = std::make_unique<blocks::Adder>(*this, "Sm3", k2->y.format(), mul6->p.format(), k2->y.format(), Overflow::saturate);
    sm3->a(k2->y); sm3->b(mul6->p); sm3->subtracts(one.y);
    mul7 = std::make_unique<blocks::Multiplier>(*this, "MUL7", prom.data.format(), sm3->sum.format(), Format::u(g, g),
                                                Quant::round_half_even, Overflow::saturate);
    mul7->a(prom.data); mul7->b(sm3->sum); mul7->clk(clk);
    r = &mul7->p;
  }
  // 1/d = r·2^−e, shifted back by wiring into a word wide enough to be exact.
  msr.sel(esel.y);
  for (int e = 0; e <= nb + 1; ++e) {
    shr.push_back(std::make_unique<blocks::WiredShift>(*this, fmt::format("SHR{}", e), r->format(), -e,
                                                       msr.y.format()));
    shr.back()->x(*r);
    msr.in(static_cast<unsigned>(e))(shr.back()->y);
  }
  mul2.a(rg1.q); mul2.b(msr.y); mul2.clk(clk);
  // clang-format on
  colour_stage(mul2.p, load);
}

template Schlick::Schlick(Simulator&, std::string, const Signal*, const Config&);
template Schlick::Schlick(Module&, std::string, const Signal*, const Config&);

} // namespace hwsim::figures
