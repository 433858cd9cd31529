// Fig. 2.11 — the sequential set-up block of the forward-difference
// generator (docs/THESIS.md §3.3.7): register RG, adder Sm, multiplier MUL and key
// block BK form, for one component, W_0 = (G·Δt + P)·Δt and, by a wired left
// shift, 2G·Δt². Not a device of its own: the SU child of each lane of
// Fig. 2.10 (blocks/figures/ch2/fig2_10.hpp), run by its microprogram.
//
// Reading the figure. The text: G into RG with BK closed (the adder adds
// zero); MUL gives G·Δt, stored in RG; BK opens and passes P: G·Δt + P,
// multiplied by Δt gives W_0; for 2GΔt², BK closed, G·Δt is multiplied by Δt
// again and shifted left by wiring. Built as the chain
//   Mx (G or RG) → Sm (+ BK: P or 0) → MUL (×Δt) → RG
// so the ring RG → Sm → MUL → RG does every step, and "G into the register"
// is Mx presenting G to the adder in the first clock (G·Δt reaches RG in that
// same clock; loading G into RG first would cost a clock and the same
// multiplexer on RG's input). Three clocks, BK closed / open / closed:
//   1  Mx G,  BK closed:  MUL = G·Δt            → RG
//   2  Mx RG, BK open:    MUL = (G·Δt + P)·Δt    = W_0 (the generator loads it)
//   3  Mx RG, BK closed:  MUL = G·Δt·Δt          → RG;  SHL: D = 2·RG = 2G·Δt²
// RG then holds G·Δt² for the whole span and SHL's wires carry D.
#pragma once

#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/key_block.hpp"
#include "blocks/primitives/multiplexer.hpp"
#include "blocks/primitives/multiplier.hpp"
#include "blocks/primitives/register.hpp"
#include "blocks/primitives/wired_shift.hpp"

namespace hwsim::figures {

class Fig2_11Block final : public Module {
public:
  /// `g`, `p`: the component's G and P (Fig. 2.8's words); `dt`: Δt; `fd`:
  /// the word of every value here (s6.Y, see fig2_10.hpp).
  Fig2_11Block(Module& parent, std::string name, const Signal& clk, const Signal& g, const Signal& p, const Signal& dt,
               Format fd);

  const Signal& w0() const { return mul.p; } // W_0 while BK is open
  const Signal& d() const { return shl.y; }  // 2G·Δt² once RG holds G·Δt²

  blocks::Constant zero;  // tie-off
  blocks::WiredShift wg;  // WG: G on the s6.Y bus (wires)
  blocks::WiredShift wp;  // WP: P on the s6.Y bus (wires)
  blocks::Multiplexer mx; // Mx: G (0) or RG (1) → Sm
  blocks::KeyBlock bk;    // BK: P when open, else 0 → Sm
  blocks::Adder sm;       // Sm: Mx + BK
  blocks::Multiplier mul; // MUL: Sm·Δt, rounded half-even to s6.Y
  blocks::Register rg;    // RG: G·Δt, then G·Δt²
  blocks::WiredShift shl; // SHL: 2·RG, the wired left shift
};

} // namespace hwsim::figures
