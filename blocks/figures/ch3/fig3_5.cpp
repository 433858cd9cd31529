// Fig. 3.5 netlist.
//
// Formats (F = frac_bits, default 29):
//  - intensities I (RG1, RG3, Sm, MUL's product, the I(0)/I(1) buses):
//    s3.F. A dot product of unit vectors lies in [−1, 1], but 2I·cos θ
//    reaches ±2 and the adder's operands share its format: two integer bits
//    and the sign.
//  - cos θ (RG2): u1.F, θ ∈ [0, 90°].
//  - MUL rounds half-even; Sm saturates (it cannot overflow in the domain).
//
// Why F = 29 (32-bit words, a 32×30 multiplier): the recurrence amplifies
// rounding. Let u = 2^−(F+1), x(t) the exact recurrence through the exact
// I(0), I(1), cos θ, with |x(t)| ≤ A (A ≤ 1 for a dot product of unit
// vectors), and e(t) the hardware's error. Then
//   e(t+1) = 2ĉ·e(t) − e(t−1) + r(t),  r(t) = MUL's rounding + 2(ĉ − c)·x(t),
// |MUL's rounding| ≤ u, |ĉ − c| ≤ u, e(0), e(1) the inputs' roundings (≤ u).
// A disturbance at step k reaches step t as r(k)·U_{t−k−1}(ĉ), U the Chebyshev
// polynomial of the second kind, |U_n| ≤ n + 1; e(0), e(1) reach it through
// −U_{t−2} and U_{t−1}. Summed:
//   |e(t)| ≤ u·(t(t−1)/2 + 2A·t(t−1)/2 + 2t − 1) ≤ u·(1.5·t(t−1) + 2t − 1).
// Against the thesis's approximation ĉ − c is (cos φ − 1)/(m−1)² + 1 −
// cos(φ/(m−1)) ≈ θ²φ²/24 (θ = φ/(m−1)) in place of u: at the last pixel that
// term alone is up to A·φ⁴/24, 0.25 at φ = 90°, whatever m is — the
// endpoint drift, which extra bits cannot remove.
// For the last pixel of a 1024-pixel span the bound is 1.57·10⁶·u: F = 29
// keeps it under 2^−9, half an 8-bit colour step, over the whole domain
// (the bound allows m ≤ 209 at F = 24, 836 at 28; F = 24 is measured 3·10⁻²
// off at m = 1024). `hwsim sweep fig3_5` tabulates the measured error against
// F and m beside the F the bound asks for; tests/blocks/ch3_angular_test.cpp checks
// the bound pixel by pixel.
//
// Where the thesis (§3.3, Fig. 3.5) is unclear or silent, and what is built:
//  - It writes cos(φ/m) and CT ← m − 2 for a half-open span of m steps; the
//    span here includes both ends, so θ = φ/(m − 1), and the approximation
//    is (cos φ − 1)/(m − 1)² + 1 (cos=thesis). CT ← m − 2 stays right: the two
//    software pixels plus m − 2 computed ones are m.
//  - It loads RG1, RG3 "with the first two pixels' intensities" without a
//    path: multiplexers MS1, MS3 pick the host's I(0), I(1) on the load clock
//    and RG3, Sm afterwards.
//  - It does not say where the intensities leave: the frame buffer takes RG1,
//    the oldest value, every clock, so I(0) and I(1) leave the same way and
//    the block writes m values in m + 1 clocks.
//  - Its approximation of cos(φ/m) is only the first two Taylor terms of
//    cos φ scaled; the endpoint drift it causes (below) is not mentioned.
//
// The same block serves N·H (thesis §3.3, last paragraph; its OCR reads
// "H·L", a constant along the span — the paragraph before names H·N): the
// recurrence N(t+1) = 2N(t)·cos θ − N(t−1) holds for the slerp normal, and a
// dot product with a constant vector V is linear, so N(t)·V obeys it too,
// whatever V is. Load I(0) = N_a·H, I(1) = N(θ)·H (the bench's inputs_for
// does that for any V); the outputs are then cos γ per pixel, as Fig. 3.2 gives. The thesis
// runs both products on one block with RG2 (cos θ) shared: a second bank
// RG1, RG3, MUL, Sm beside this one. `hwsim sweep fig3_5` compares the two on
// the same N·H spans.
#include "blocks/figures/ch3/fig3_5.hpp"

namespace hwsim::figures {

template <class Place>
Fig3_5::Fig3_5(Place& place, std::string name, const Signal* clk_in, const Signal* start_in, const Config& c)
    : Device(place, std::move(name), clk_in, start_in, Pins::keep), frac_(c.frac), i0(*this, "i0", value_format(frac_)),
      i1(*this, "i1", value_format(frac_)), cos_bus(*this, "cos", cos_format(frac_)), m2(*this, "m2", Format::u(10, 0)),
      zero(*this, "ZERO", Format::bit(), 0), one(*this, "ONE", Format::bit(), 1),
      ms1(*this, "MS1", value_format(frac_), 2), ms3(*this, "MS3", value_format(frac_), 2),
      rg1(*this, "RG1", value_format(frac_)), rg2(*this, "RG2", cos_format(frac_)),
      rg3(*this, "RG3", value_format(frac_)), x2(*this, "X2", value_format(frac_), 1),
      mul(*this, "MUL", x2.y.format(), cos_format(frac_), value_format(frac_), Quant::round_half_even,
          Overflow::saturate),
      sm(*this, "Sm", value_format(frac_), Overflow::saturate), ct(*this, "CT", 10),
      fb(*this, "FB", value_format(frac_)), seq(*this, "SEQ", c.program) {
  for (Signal* s : {&i0, &i1, &cos_bus, &m2}) s->set_external();
  // clang-format off
  ms1.in(0)(rg3.q); ms1.in(1)(i0); ms1.sel(seq.control("MS.sel"));
  ms3.in(0)(sm.sum); ms3.in(1)(i1); ms3.sel(seq.control("MS.sel"));
  rg1.clk(clk); rg1.d(ms1.y); rg1.en(seq.control("RG1.en")); rg1.clr(zero.y);
  rg2.clk(clk); rg2.d(cos_bus); rg2.en(seq.control("RG2.en")); rg2.clr(zero.y);
  rg3.clk(clk); rg3.d(ms3.y); rg3.en(seq.control("RG3.en")); rg3.clr(zero.y);
  x2.x(rg3.q);
  mul.clk(clk); mul.a(x2.y); mul.b(rg2.q);
  // Sm = MUL − RG1: the subtractor is an adder with b inverted and carry-in 1.
  sm.a(mul.p); sm.b(rg1.q); sm.subtracts(one.y);
  ct.clk(clk); ct.ld(m2); ct.load(seq.control("CT.load")); ct.clr(zero.y); ct.en(seq.control("CT.en"));
  ct.up(zero.y);
  fb.clk(clk); fb.d(rg1.q); fb.valid(seq.control("FB.we"));
  seq.clk(clk); seq.start(start()); seq.status("CT.tc")(ct.tc);
  // clang-format on
}

template Fig3_5::Fig3_5(Simulator&, std::string, const Signal*, const Signal*, const Config&);
template Fig3_5::Fig3_5(Module&, std::string, const Signal*, const Signal*, const Config&);

} // namespace hwsim::figures
