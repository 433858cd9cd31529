// Fig. 2.10 — the pixel normals of a span by forward differences (docs/THESIS.md
// §3.2, §3.3.7): two accumulating adders per component, Rg1 (with Sm1) forming
// W_t and Rg2 (with Sm2) forming N_t+Δt, fed by the Fig. 2.11 set-up block SU
// with W_0 = (G·Δt + P)·Δt and D = 2G·Δt². Per pixel only additions:
//   N_i+1 = N_i + W_i,  W_i+1 = W_i + D.
// One microprogram (microcode/fig2_10.uc) runs SU's three set-up clocks
// (loading Rg1 ← W_0 and Rg2 ← Q' on the way) and then the generator, one
// pixel a clock: m + 3 clocks a span.
//
// Components: three lanes X, Y, Z, each with its own SU. SU is sequential
// but needs only three clocks, and its RG holds G·Δt² for the whole span, so
// D needs no register of its own. One SU time-multiplexed over x, y, z would
// save two multipliers and two adders but need three D registers, wider
// multiplexers and six more set-up clocks per span.
//
// What the generator computes. With Δ the Δt word (1/(m − 1) rounded,
// as in Fig. 2.9a), the recurrences sum to
//   N_i = Q + i·W_0 + i(i − 1)/2·D = Q + P·(iΔ) + G·(iΔ)²,
// the same quadratic at the same t = iΔ as Figs. 2.9a and 2.9b: the schemes
// differ only in rounding.
//
// Formats, and the growth of the rounding. The accumulators add exactly, so
// an error δW in W_0 and δD in D reach pixel i as
//   δN_i = i·δW + i(i − 1)/2·δD          (linear in i, and quadratic),
// which for i up to 255 multiplies δD by 32 385. SU works on Y = F + 18
// fraction bits and rounds each product half-even (u = 2^−(Y+1)):
//   RG  = G·Δ + e1                                   |e1| ≤ u
//   W_0 = (G·Δ + e1 + P)·Δ + e2  → |δW| ≤ u(1 + Δ)
//   RG' = (G·Δ + e1)·Δ + e3,  D = 2·RG'  → |δD| ≤ 2u(1 + Δ)
// so |δN_i| ≤ u(1 + Δ)(i + i(i − 1)) = u(1 + Δ)·i², largest at the last pixel
// i = m − 1, where (1 + Δ)(m − 1)² ≈ m(m − 1) = 65 280 for m = 256 (< 2^16).
// Keeping that within 1/8 of an output LSB, 2^−(Y+1)·2^16 ≤ 2^−(F+3), needs
// Y ≥ F + 18: hence 18 guard bits (kFdGuardBits). The output then rounds to
// nearest (Q' carries the half LSB, TRN drops the wires below 2^−F): each
// component is within ½ + 1/8 LSB of the quadratic at t = iΔ, against
// ½ + 1/32 for Fig. 2.9a, so the two schemes' words differ by at most 1 LSB.
// (Spans of 257–511 pixels run, with a warning: δN reaches ½ LSB at 511.)
//   W, N, D, SU's words  s6.Y   |G|, |P| < 16 for any Fig. 2.8 inputs, Δ ≤ 1:
//                               |G·Δ + P| < 32 and |D| < 32, so s6.Y holds
//                               every set-up word without wrapping; Rg1 and
//                               Rg2 saturate. 40 bits at F = 16.
//   Q'                   s5.Y   Q + ½·2^−F (HalfLsbWire)
#pragma once

#include "blocks/figures/ch2/fig2_11.hpp"
#include "blocks/figures/ch2/quad_span.hpp"
#include "blocks/primitives/accumulating_adder.hpp"

namespace hwsim::figures {

namespace quad {
/// Fraction bits of the forward-difference words beyond F (see fig2_10.hpp).
inline constexpr int kFdGuardBits = 18;
/// s6.Y, Y = F + kFdGuardBits.
inline Format fd_format(int frac) { return Format::s(6 + frac + kFdGuardBits, frac + kFdGuardBits); }
} // namespace quad

/// One component: SU (Fig. 2.11), Rg1/Sm1, Rg2/Sm2 and the output word's wires.
class Fig2_10Lane final : public Module {
public:
  Fig2_10Lane(Module& parent, std::string name, const Signal& clk, const GpqLane& gpq, const Signal& q_rounded,
              const Signal& dt, Format fd, Format out);

  blocks::Constant zero;         // tie-off
  Fig2_11Block su;               // SU: W_0 and D = 2G·Δt² (Fig. 2.11)
  blocks::AccumulatingAdder rg1; // Rg1 (with Sm1): W ← W_0, then W ← W + D
  blocks::AccumulatingAdder rg2; // Rg2 (with Sm2): N ← Q', then N ← N + W
  blocks::WiredShift trn;        // TRN: drops the guard bits (truncation; with Q' it rounds) → s2.F
};

class Fig2_10 final : public QuadraticSpan {
public:
  /// Clocks of a span of m pixels: 3 set-up, then one a pixel.
  static std::uint64_t clocks_for(unsigned m) { return m + 3ull; }
  const Fig2_10Lane& lane(int i) const { return i == 0 ? x : i == 1 ? y : z; }

  /// Alone, on its own pins (`sim`), or inside a parent on its clock and
  /// start (`{parent, clk, start}`: Fig. 4.10's BVNT).
  Fig2_10(const Placement& at, std::string name, const Config& c);

  Fig2_10Lane x, y, z;      // X, Y, Z
  microcode::Sequencer seq; // SEQ: uPC + CROM
};

} // namespace hwsim::figures
