// Fig. 2.6 — one bisection step N = (N_a + N_b)/sqrt(2 + z), z = 2(N_a·N_b)
// (docs/THESIS.md §3.1, §3.3.2): the dot product of Fig. 2.4 (DOTAB), the ×2 by wiring
// (X2), registers Rg3, Rg2 holding N_a, N_b and Rg1 (inside the Fig. 2.5
// polynomial POLY) holding z, adders Sm2 forming N_a + N_b, and the third
// multiplier block MUL3 scaling it by POLY's y. One clock: Rg1–Rg3 load
// together; the rest is combinational from them.
//
// Bisector is the step itself (a plain Module), so Fig. 2.7 reuses the same
// netlist; Fig2_6 is the figure's device around it: the host's N_a, N_b, the
// one-instruction sequencer, NORM.
//
// Domain: the thesis's polynomial holds for z ∈ [√2, 2], pairs at most 45°
// apart. Beyond, the direction of N stays exact (it is N_a + N_b scaled) but
// its length is off by the polynomial's extrapolation error: −3.7 % at 90°
// with thesis-2 (see `hwsim sweep fig2_6`, table "by pair angle"). With
// domain=wide POLY adds fitted pieces down to z = 0 (90°).
//
// Accuracy (defaults: coeffs=thesis-2, F = 16, pairs up to 45°). Sm2's sum is
// exact, so N's direction is exact up to MUL3's rounding: ≤ 0.001° (with the
// inputs' own rounding). Its length is sqrt(2 + z)·y: | |N| − 1 | is the
// polynomial's relative error ρ plus ≤ 1 LSB. With the thesis's sets ρ is
// 2.0·10⁻³ (thesis-2) and 2.2·10⁻³ (thesis-1) — 130 LSB, which no width can
// remove; minimax-rel-2 gives 4.0·10⁻⁵ (measured 4.6·10⁻⁵ with rounding).
// tests/blocks/ch2_norm_test.cpp derives the bounds.
#pragma once

#include "blocks/figures/ch2/fig2_4.hpp"
#include "blocks/figures/ch2/fig2_5.hpp"
#include "blocks/figures/trio.hpp"
#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/multi_operand_adder.hpp"
#include "blocks/primitives/multiplier.hpp"
#include "blocks/primitives/register.hpp"
#include "blocks/primitives/wired_shift.hpp"

#include <array>

namespace hwsim::figures {

/// The bisection device. Formats (F = frac):
///   N_a, N_b, N   s2.F       unit components
///   DOT products  s2.(F+4)   4 guard bits: the dot product's three roundings
///                            move z by ≤ 3·2^−(F+4), and y by |dy/dz| ≤ 0.09
///                            times that — nothing at F bits
///   z             s3.(F+3)   2·dot by wiring (same bits, point moved)
///   y             s2.(F+4)   InvSqrtPoly::coeff_format
///   N_a + N_b     s3.F       exact (|sum| ≤ 2)
///   N             s2.F       MUL3 rounds half-even, saturates
class Bisector final : public Module {
public:
  Bisector(Module& parent, std::string name, const Signal& clk, const Signal& en, Signals3 na, Signals3 nb,
           const std::vector<double>& coeffs, bool wide, int frac);

  static Format unit(int frac) { return Format::s(frac + 2, frac); }
  const Signal& n(std::size_t i) const { return mul3[i].p; }
  const Signal& z_in() const { return x2.y; } ///< 2·(a·b) of the inputs, before Rg1

  blocks::Constant zero;         // tie-off 0
  Fig2_4 dot;                    // DOTAB: N_a·N_b (Fig. 2.4)
  blocks::WiredShift x2;         // X2: z = 2·dot, by wiring
  InvSqrtPoly poly;              // POLY: Rg1 and 1/sqrt(2 + z) (Fig. 2.5)
  Trio<blocks::Register> rg3;    // Rg3: N_a
  Trio<blocks::Register> rg2;    // Rg2: N_b
  Trio<blocks::Adder> sm2;       // Sm2: N_a + N_b
  Trio<blocks::Multiplier> mul3; // MUL3: (N_a + N_b)·y
};

class Fig2_6 final : public Device {
public:
  struct Config {
    std::vector<double> coeffs; ///< 1/sqrt(2 + z): a0..ad (Fig. 2.5)
    bool wide = false;          ///< POLY's fitted pieces below √2
    int frac = 16;              ///< F
    microcode::Program program; ///< assembled against the control word it declares
  };

  Fig2_6(Simulator& sim, std::string name, const Config& c);

  Signal nax, nay, naz;     // N_a (held by the host)
  Signal nbx, nby, nbz;     // N_b
  microcode::Sequencer seq; // SEQ: one instruction, NORM.en
  Bisector norm;            // NORM: the bisection step
};

} // namespace hwsim::figures
