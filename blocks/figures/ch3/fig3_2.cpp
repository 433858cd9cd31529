// Fig. 3.2 netlist and its microprogram's controls.
//
// Formats (F = frac_bits, default 16):
//  - cos β, cos γ: s2.F (formats::unit: an 18-bit multiplier operand).
//  - angles (Δφ, ψ, φ, PSm, Sm): s3.(F+10), radians. Two integer bits hold
//    |angle| ≤ π < 4; the 10 guard bits keep the drift of PSm — it adds Δφ's
//    rounding (≤ ½ LSB) once per pixel — below ½ LSB of cos γ for spans up to
//    1024 pixels: 1024 · 2^−(F+11) = 2^−(F+1).
//  - PROM: prom_addr_bits A (default 14) address the top bits of |angle| in
//    [0, 4) rad, step s = 2^(2−A); only addresses up to π are stored. Data
//    s2.(D−2), D = prom_data_bits (default F + 2, the unit format). The
//    address truncation costs ≤ s/2 = 2^(1−A) (each word is its cell's
//    midrange); A = 14 gives 1.2·10⁻⁴ for 12 868 words × 18 bits (232 kbit).
//    `hwsim sweep fig3_2` tabulates the error against A and D.
//
// Set-up contract (the software part, thesis Fig. 3.1): Δφ = φ/(m−1) and the
// φ word is (m−1)·Δφ's word exactly. The right part starts from φ − ψ, and
// only then does its sign stop land on the left part's pixel grid: the two
// parts tile the span with no pixel missing or written twice. The bench's
// load builds φ's word that way and rejects a φ that is not (m−1)·Δφ.
//
// Why Sm subtracts in one's complement (b inverted, carry-in 0): it gives
// φ − ψ − 1 LSB. The missing LSB makes the right part's sign stop strict: the
// left part writes the pixels with iΔφ ≤ ψ, the right part those with
// jΔφ > ψ, so a pixel exactly on the foot is written once. And Sm's sign is
// then exactly "ψ ≥ φ" (foot at or past N_b), which the first microinstruction
// needs. The right part's angles are 2^−(F+10) rad short: below every other error.
//
// Where the thesis (§3.2, Fig. 3.2) is unclear or silent, and what is built:
//  - Its formula (3.23) for cos β and ψ is lost in the OCR; angular::span_setup
//    (the software half) is a reconstruction (docs/THESIS.md §4.2.1), exact for the
//    slerp normal.
//  - It divides by m (a half-open span); here Δφ = φ/(m − 1), both ends included.
//  - It reads the stop "by the sign of the output carry P" of PSm. For an
//    accumulator that starts ≥ 0 and subtracts Δφ > 0, the borrow of the
//    crossing subtraction (carry out 0) and the sign of its result coincide.
//    But a load leaves the carry 0 whatever it loads, so on the right part's
//    first clock (PSm = φ − ψ − 1 LSB ≥ 0) the carry would end the part at
//    once; the sign bit is right on every clock and is what the microprogram
//    tests. PSm's sub input (P) is wired to 1: it never adds.
//  - It says the right part is done "the same way" from ψ' = φ − ψ, not where
//    its pixels go: it runs from N_b back toward the foot, so counter CT,
//    the frame-buffer address, counts up in the left part and down in the
//    right. Who forms φ − ψ is not said: adder Sm does, from the φ and ψ buses.
//  - Feet of H outside the span (ψ < 0, ψ ≥ φ) are not covered: the
//    microprogram then runs only the right part or only the left (which Cmp,
//    shown in the figure's text, ends at pixel m − 1).
//  - The PROM's size, resolution and contents are not given: the address and
//    data widths are parameters, the words each cell's midrange.
#include "blocks/figures/ch3/fig3_2.hpp"

#include "blocks/figures/formats.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>

namespace hwsim::figures {

namespace {

constexpr double pi = std::numbers::pi;

Format prom_data_format(int bits) { return Format::s(bits, bits - 2); }

std::vector<std::uint64_t> cos_table(int addr_bits, int data_bits) {
  const Format fd = prom_data_format(data_bits);
  std::vector<std::uint64_t> w(Fig3_2::prom_words(addr_bits));
  for (std::size_t a = 0; a < w.size(); ++a)
    w[a] = from_double(Fig3_2::prom_value(a, addr_bits), fd, Quant::round_half_even, Overflow::saturate).bits;
  return w;
}

} // namespace

// ---------------------------------------------------------------- the scheme

double Fig3_2::prom_value(std::size_t a, int addr_bits) {
  const double s = std::ldexp(1.0, 2 - addr_bits);
  const double lo = std::min(static_cast<double>(a) * s, pi), hi = std::min(static_cast<double>(a + 1) * s, pi);
  return (std::cos(lo) + std::cos(hi)) / 2; // cos decreases on [0, π]: its midrange on the cell
}

std::size_t Fig3_2::prom_words(int addr_bits) {
  return static_cast<std::size_t>(std::floor(std::ldexp(pi, addr_bits - 2))) + 1;
}

template <class Place> Fig3_2::Fig3_2(Place& place, std::string name, const Signal* clk_in, const Config& c)
    : Device(place, std::move(name), clk_in, nullptr, Pins::keep), frac_(c.frac), addr_bits_(c.addr_bits),
      data_bits_(c.data_bits), dphi(*this, "dphi", angle_format(frac_)),
      cos_beta(*this, "cos_beta", formats::unit(frac_)), psi(*this, "psi", angle_format(frac_)),
      phi(*this, "phi", angle_format(frac_)), m1(*this, "m1", Format::u(10, 0)), zero(*this, "ZERO", Format::bit(), 0),
      one(*this, "ONE", Format::bit(), 1), rg1(*this, "RG1", dphi.format()), rg2(*this, "RG2", cos_beta.format()),
      sm(*this, "Sm", dphi.format()), ms(*this, "MS", dphi.format(), 2), psm(*this, "PSm", dphi.format()),
      aw(*this, "AW", dphi.format(), addr_bits_ - 2, Format::u(addr_bits_, 0)),
      prom(*this, "PROM", Format::u(addr_bits_, 0), prom_data_format(data_bits_), cos_table(addr_bits_, data_bits_),
           blocks::PastEnd::last_word),
      mul(*this, "MUL", cos_beta.format(), prom_data_format(data_bits_), formats::unit(frac_), Quant::round_half_even,
          Overflow::saturate),
      ct(*this, "CT", 10), cmp(*this, "Cmp", Format::u(10, 0)), wg(*this, "WG", Format::bit(), 2),
      fbx(*this, "FBx", Format::u(10, 0)), fbd(*this, "FBd", formats::unit(frac_)), seq(*this, "SEQ", c.program) {
  for (Signal* s : {&dphi, &cos_beta, &psi, &phi, &m1}) s->set_external();
  // clang-format off
  rg1.clk(clk); rg1.d(dphi); rg1.en(seq.control("RG1.en")); rg1.clr(zero.y);
  rg2.clk(clk); rg2.d(cos_beta); rg2.en(seq.control("RG2.en")); rg2.clr(zero.y);
  // Sm = φ + ~ψ (carry-in 0): φ − ψ − 1 LSB, see the top of the file.
  sm.a(phi); sm.b(psi); sm.sub(one.y); sm.cin(zero.y);
  ms.in(0)(psi); ms.in(1)(sm.sum); ms.sel(seq.control("MS.sel"));
  psm.clk(clk); psm.d(rg1.q); psm.ld(ms.y); psm.load(seq.control("PSm.load")); psm.clr(zero.y);
  // Subtract mode for good, as the thesis has it: the addend inverted and the
  // carry input P held at logic 1 (two's complement), no control line.
  psm.en(seq.control("PSm.en")); psm.sub(one.y);
  aw.x(psm.q);
  prom.addr(aw.y);
  mul.clk(clk); mul.a(rg2.q); mul.b(prom.data);
  // WG: a negative PSm means the angle has passed the foot — this pixel
  // belongs to the other part, so neither write it nor count it.
  wg.in(0)(seq.control("WE")); wg.in(1)(zero.y); wg.sel(psm.sign);
  ct.clk(clk); ct.ld(m1); ct.load(seq.control("CT.load")); ct.clr(seq.control("CT.clr")); ct.en(wg.y);
  ct.up(seq.control("CT.up"));
  cmp.a(ct.q); cmp.b(m1);
  fbx.clk(clk); fbx.d(ct.q); fbx.valid(wg.y);
  fbd.clk(clk); fbd.d(mul.p); fbd.valid(wg.y);
  seq.clk(clk);
  if (!parent()) seq.start(start()); // alone; inside a parent, start_on()
  seq.status("PSm.sign")(psm.sign); seq.status("Sm.sign")(sm.sign); seq.status("CT.tc")(ct.tc);
  // clang-format on
  seq.status("Cmp.eq")(cmp.eq);
}

template Fig3_2::Fig3_2(Simulator&, std::string, const Signal*, const Config&);
template Fig3_2::Fig3_2(Module&, std::string, const Signal*, const Config&);

} // namespace hwsim::figures
