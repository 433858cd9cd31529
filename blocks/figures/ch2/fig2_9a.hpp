// Fig. 2.9a — the pixel normals of a span by direct evaluation of
// N_t = G t² + P t + Q (docs/THESIS.md §3.3.5): register Rg, cleared, accumulates Δt
// into t; MUL forms t²; per component ⊗1 (MUL1) forms P·t, ⊗2 (MUL2) G·t²,
// Sm2 and Sm3 sum them with Q. The span's set-up (N_c by the h device, G, P,
// Q by Fig. 2.8) runs in the first clock, then one pixel a clock: m + 1
// clocks a span. Microcoded (microcode/fig2_9a.uc).
#pragma once

#include "blocks/figures/ch2/quad_span.hpp"
#include "blocks/primitives/accumulating_adder.hpp"
#include "blocks/primitives/multiplier.hpp"

namespace hwsim::figures {

/// One component's ⊗1, ⊗2, Sm2, Sm3 and the output word's wires.
class Fig2_9aLane final : public Module {
public:
  Fig2_9aLane(Module& parent, std::string name, const Signal& clk, const GpqLane& gpq, const Signal& q_rounded,
              const Signal& t, const Signal& t2, Format out);

  blocks::Constant zero;   // tie-off
  blocks::Multiplier mul1; // ⊗1: P·t, rounded half-even to s5.X
  blocks::Multiplier mul2; // ⊗2: G·t², rounded half-even to s5.X
  blocks::Adder sm2;       // P·t + G·t²
  blocks::Adder sm3;       // + Q' (Q with the rounding half LSB)
  blocks::WiredShift trn;  // TRN: drops the guard bits (truncation; with Q' it rounds) → s2.F
};

class Fig2_9a final : public QuadraticSpan {
public:
  /// Alone, on its own pins (`sim`), or inside a parent on its clock and
  /// start (`{parent, clk, start}`: Fig. 4.10's BVNT).
  Fig2_9a(const Placement& at, std::string name, const Config& c);

  blocks::Constant zt;          // tie-off 0 (Rg's unused parallel load)
  blocks::AccumulatingAdder rg; // Rg (with its adder Sm1): t ← t + Δt
  blocks::Multiplier mul;       // MUL: t², rounded half-even to u1.X
  Fig2_9aLane x, y, z;          // X, Y, Z
  microcode::Sequencer seq;     // SEQ: uPC + CROM
};

} // namespace hwsim::figures
