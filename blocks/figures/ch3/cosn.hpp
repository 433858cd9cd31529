// Exact cos^n γ by repeated squaring (right-to-left binary powering), the
// baseline the reduced-degree models of chapter 3 are measured against:
// every clock one pass P ← P·(N₀ ? X : 1), X ← X², N ← N >> 1, on two
// multipliers. Microcoded (microcode/cosn.uc); 1 + max(2, bit length of n)
// clocks. `CosnUnit` is the powering unit (another device may embed it);
// `Cosn` is the `cosn` specular-model device around it.
#pragma once

#include "blocks/figures/ch3/specular_model.hpp"
#include "blocks/primitives/comparator.hpp"
#include "blocks/primitives/multiplexer.hpp"
#include "blocks/primitives/wired_shift.hpp"
#include "microcode/sequencer.hpp"

namespace hwsim::figures {

/// The powering device: RGX (x^(2^i)), RGN (n >> i), RGP (the product so
/// far), the load multiplexers MSX, MSN, MSP, the bit selector MSB, the
/// squarer MUL1 and the multiplier MUL2, the comparator CMPN and its own
/// sequencer SEQ. c and n are sampled on the start clock only.
class CosnUnit final : public Module {
public:
  /// `fc`: the format of the cos γ operand; `fx`: the working format of X
  /// and P (signed, with the integer 1, at least fc's fraction bits — more
  /// are guard bits); `fn`: the exponent's (unsigned integer). Products round
  /// to nearest even.
  CosnUnit(Module& parent, std::string name, Format fc, Format fx, Format fn, microcode::Program program);
  /// Binds the clock, the start pulse and the operands.
  void connect(const Signal& clk, const Signal& start, const Signal& c, const Signal& n);

  /// Clocks from start to done for exponent n: 1 + max(2, bit length of n).
  static unsigned clocks(unsigned n);

  /// cos^n γ; valid once the sequencer's done is up.
  const Signal& result() const { return rgp.q; }

  blocks::Constant zero;    // tie-off 0
  blocks::Constant k1;      // the wired 1.0 (P's initial value; the factor for a 0 bit)
  blocks::Constant k3;      // the wired 3 (CMPN: N > 3 means two passes or more remain)
  blocks::Multiplier mul1;  // MUL1: X² (RGX squared)
  blocks::Multiplier mul2;  // MUL2: P·(N₀ ? X : 1)
  blocks::WiredShift cw;    // CW: cos γ widened to the working format, wired (exact)
  blocks::WiredShift shn;   // N >> 1, wired (truncating)
  blocks::WiredShift n0;    // N₀, the low bit of RGN, wired
  blocks::Multiplexer msx;  // MSX: X² or cos γ (LD)
  blocks::Multiplexer msn;  // MSN: N >> 1 or n (LD)
  blocks::Multiplexer msp;  // MSP: the product or 1 (LD)
  blocks::Multiplexer msb;  // MSB: 1 or X, selected by N₀
  blocks::Register rgx;     // RGX: cos γ^(2^i)
  blocks::Register rgn;     // RGN: n >> i
  blocks::Register rgp;     // RGP: the product of the powers for the bits seen so far
  blocks::Comparator cmpn;  // CMPN: RGN > 3
  microcode::Sequencer seq; // SEQ: uPC + CROM (microcode/cosn.uc)
};

/// The `cosn` device: CosnUnit COSN on the pins cos γ and n (alone) or on
/// the parent's cos γ stream (inside Fig. 4.10's BVBRDF), and the colour
/// stage on its result. Not clamped: cos^n is exact up to rounding.
class Cosn final : public SpecularModel {
public:
  struct Config {
    int frac = 16;              ///< F
    int n_bits = 8;             ///< the exponent's width
    int guard_bits = 0;         ///< of X and P beyond cos γ's fraction bits
    microcode::Program program; ///< assembled against the control word it declares
  };
  /// Alone, on its own pins.
  Cosn(Simulator& sim, std::string name, const Config& c) : Cosn(sim, std::move(name), nullptr, c) {}
  /// Inside `parent` on its clock, the pins kept; cos_stream() gives COSN its operand and start.
  Cosn(Module& parent, std::string name, const Signal& clk, const Config& c) : Cosn(parent, std::move(name), &clk, c) {}
  /// Inside a parent: one powering run of `cos` (and the exponent pin n) on each `go`.
  void cos_stream(const Signal& cos, const Signal& go) override { unit.connect(clk, go, cos, n); }

private:
  template <class Place> Cosn(Place& place, std::string name, const Signal* clk, const Config& c);

public:
  CosnUnit unit; // COSN
};

} // namespace hwsim::figures
