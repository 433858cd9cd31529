// Fig. 2.9b — the pixel normals of a span by Horner's form
// N_t = (G·t + P)·t + Q on one multiplier and one adder per component,
// pipelined (docs/THESIS.md §3.3.6): Mx1 → ⊗ → Sm → Rg, with Mx2 choosing the adder's
// second operand. The t generator is Fig. 2.9a's (TG: its Rg with adder Sm1).
// Microcoded (microcode/fig2_9b.uc).
//
// Reading the figure. The OCR keeps the chain Mx1, ⊗, Mx2, Sm, Rg and the
// text: P first in the register, G on Mx1; ⊗ gives G·t, the adder G·t + P;
// through Mx1 that goes back to ⊗, giving (G·t + P)·t, "stored in the
// register"; next clock Mx2 feeds Q to the adder: N_t. Built here:
//   Mx1   G or Rg (the running Horner value) → ⊗'s multiplicand; t the multiplier
//   MUL   ⊗, with one pipeline register on its product (the register that
//         holds (G·t + P)·t while the adder adds Q — the conveyor of the text)
//   Mx2   P or Q' → the adder's second operand (P reaches the adder here, not
//         by a load into Rg: the same sum, one clock less)
//   Sm    product + Mx2;  Rg ← Sm
//
// Schedule. A pixel is four dependent steps — ⊗: G·t; Sm: + P; ⊗: ·t;
// Sm: + Q — one clock each, because the loop Rg → ⊗ → Sm → Rg holds two
// registers. Two pixels are in flight, offset by one clock, so ⊗ and Sm
// each work every clock (pixels 2p, 2p + 1 of pair p; phases 0–3):
//        ⊗ (→ MUL.p)               Sm (→ Rg)                 t during the clock
//   0    G·t_2p                    N_2p−1 = MUL.p + Q'       t_2p
//   1    G·t_2p+1                  G·t_2p + P                t_2p+1
//   2    (G·t_2p + P)·t_2p         G·t_2p+1 + P              t_2p
//   3    (G·t_2p+1 + P)·t_2p+1     N_2p = MUL.p + Q'         t_2p+1
// t alternates: TG.Rg adds Δt, subtracts it, adds it twice (exact integer
// steps, so t_i = i·Δt exactly as in Fig. 2.9a). The sinks take N_2p−2 and
// N_2p−1 from Rg in phases 0 and 1.
//
// Components: three lanes X, Y, Z (the thesis's blocks are scalar, "a
// component of G"), sharing TG and the control word: 2 clocks a pixel, three
// multipliers and three adders for the whole vector (Fig. 2.9a: seven
// multipliers, six adders, one clock a pixel). One lane time-multiplexed over
// x, y, z would keep one multiplier and one adder at 6 clocks a pixel, with
// three-channel G, P, Q multiplexers and a sink per component to steer.
//
// Clocks: 1 set-up + 2 per pixel + 2 (drain): 2m + 3 for even m; an odd m
// computes a phantom pixel at t = 1 + Δt (< 2, in range; never stored), 2m + 4.
// CT counts pairs: it loads ⌊(m − 1)/2⌋ (SmM's m − 1 through a wired right
// shift) and the program branches on M0, the lowest wire of m.
//
// Rounding (per component and pixel, against the same quadratic at the same
// t = i·Δt): G·t rounds half-even to X = F + 6 fraction bits (≤ ½·2^−X);
// + P exact; (G·t + P + e)·t rounds again (≤ ½·2^−X + t·½·2^−X ≤ 2^−X for
// t ≤ 1); + Q' exact; the output drops the guard bits with Q' carrying the
// half LSB, so it rounds to nearest: ≤ ½ LSB of F + 2^−X (1/64 LSB).
#pragma once

#include "blocks/figures/ch2/quad_span.hpp"
#include "blocks/primitives/accumulating_adder.hpp"
#include "blocks/primitives/multiplexer.hpp"
#include "blocks/primitives/multiplier.hpp"
#include "blocks/primitives/register.hpp"
#include "blocks/primitives/wired_shift.hpp"

namespace hwsim::figures {

/// The t generator of Fig. 2.9a: Rg with its adder Sm1, t ← t ± Δt.
class TGenerator final : public Module {
public:
  TGenerator(Module& parent, std::string name, const Signal& clk, const Signal& dt);
  const Signal& t() const { return rg.q; }

  blocks::Constant zero;        // tie-off
  blocks::Constant zt;          // tie-off 0 (Rg's unused parallel load)
  blocks::AccumulatingAdder rg; // Rg (with its adder Sm1): t ← t ± Δt
};

/// One component's Mx1, ⊗, Mx2, Sm, Rg and the output word's wires.
class Fig2_9bLane final : public Module {
public:
  Fig2_9bLane(Module& parent, std::string name, const Signal& clk, const GpqLane& gpq, const Signal& q_rounded,
              const Signal& t, Format out);

  blocks::Multiplexer mx1; // Mx1: G (0) or Rg (1) → ⊗
  blocks::Multiplier mul;  // ⊗: Mx1·t, rounded half-even to s5.X, one pipeline register
  blocks::Multiplexer mx2; // Mx2: P (0) or Q' (1) → Sm
  blocks::Adder sm;        // Sm: product + Mx2
  blocks::Register rg;     // Rg: G·t + P, then N_t
  blocks::WiredShift trn;  // TRN: drops the guard bits (truncation; with Q' it rounds) → s2.F
};

class Fig2_9b final : public QuadraticSpan {
public:
  /// Clocks of a span of m pixels: 2m + 3 (even m), 2m + 4 (odd m).
  static std::uint64_t clocks_for(unsigned m) { return 2ull * m + (m % 2 ? 4 : 3); }

  /// Alone, on its own pins (`sim`), or inside a parent on its clock and
  /// start (`{parent, clk, start}`).
  Fig2_9b(const Placement& at, std::string name, const Config& c);

  blocks::WiredShift cth;   // CTH: ⌊(m − 1)/2⌋, CT's load (pairs after the first), a wired right shift of SmM
  blocks::WiredShift m0;    // M0: the lowest wire of m (odd span)
  TGenerator tg;            // TG: t = i·Δt
  Fig2_9bLane x, y, z;      // X, Y, Z
  microcode::Sequencer seq; // SEQ: uPC + CROM
};

} // namespace hwsim::figures
