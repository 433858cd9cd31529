// The conventional per-pixel specular path the thesis's chapter 3 competes
// with: the normal interpolated linearly along the span and normalised per
// pixel (the chapter-2 baseline's interpolator and its Normaliser device),
// N·H by three multipliers and an adder, max(0, ·) by a comparator and key
// block, exact cos^n by repeated squaring (the CosnUnit device of `cosn`), and
// the colour products ks·W. CosnUnit works one pass a clock, so a pixel takes
// its 1 + max(2, bit length of n) clocks; the interpolator waits for it.
// Microcoded (microcode/baseline_specular.uc; COSN has its own sequencer).
#pragma once

#include "blocks/figures/ch2/baseline_norm.hpp"
#include "blocks/figures/ch3/cosn.hpp"
#include "blocks/figures/device.hpp"

#include "blocks/primitives/comparator.hpp"
#include "blocks/primitives/key_block.hpp"

namespace hwsim::figures {

class BaselineSpecular final : public Device {
public:
  struct Config {
    int frac = 16;                   ///< F
    int seed_bits = 6;               ///< the normaliser's PROM seed (BaselineNorm's)
    int nr = 2;                      ///< its Newton–Raphson steps
    int guard_bits = 0;              ///< COSN's X and P beyond cos γ's fraction bits
    microcode::Program program;      ///< the span's, assembled against the control word it declares
    microcode::Program cosn_program; ///< COSN's own (microcode/cosn.uc)
  };
  /// Largest span: the Δt PROM (1/(m − 1)) has 256 words.
  static constexpr int max_m = 256;
  /// Clocks for a span of m pixels at exponent n: m·k + 3, k = CosnUnit::clocks(n).
  static std::uint64_t clocks(int m, unsigned n) { return std::uint64_t(m) * CosnUnit::clocks(n) + 3; }

  BaselineSpecular(Simulator& sim, std::string name, const Config& c);
  int frac_bits() const { return frac_; }
  int guard_bits() const { return guard_; }

private:
  int frac_, guard_;

public:
  Signal nax, nay, naz;                // N_a (held by the host for the span)
  Signal nbx, nby, nbz;                // N_b
  Signal hx, hy, hz;                   // H, the unit halfway vector
  Signal ksr, ksg, ksb;                // ks·I_light for R, G, B
  Signal n;                            // the specular exponent
  Signal m;                            // span length
  blocks::Constant zero, one;          // tie-offs
  blocks::Constant zc;                 // the word 0 of cos γ's format (CMP's other operand)
  microcode::Sequencer seq;            // SEQ: the span's sequencer
  blocks::Constant one9;               // 1, for m − 1
  blocks::Adder decm;                  // DECM: m − 1
  blocks::Prom prom;                   // PROM: Δt = 1/(m − 1)
  blocks::Counter ct;                  // CT: pixels left to start
  Trio<blocks::Adder> smd;             // SmD: N_b − N_a
  Trio<blocks::Multiplier> muld;       // MULD: Δv = (N_b − N_a)·Δt
  Trio<blocks::WiredShift> naw;        // NAW: N_a on v's wider bus
  Trio<blocks::AccumulatingAdder> va;  // VA: v = N_a + iΔv, += Δv per pixel
  Trio<blocks::WiredShift> vt;         // VT: v cut to F + 4 fraction bits for the normaliser
  Normaliser norm;                     // NORM: N = v/|v|
  Trio<blocks::Multiplier> mulh;       // MULH: N_i·H_i
  blocks::MultiOperandAdder smh;       // SmH: N·H
  blocks::Comparator cmp;              // CMP: N·H > 0
  blocks::KeyBlock bk;                 // BK: cos γ = max(0, N·H)
  CosnUnit cosn;                       // COSN: cos^n γ
  blocks::Multiplexer wg;              // WG: GO gated off while COSN is busy (COSN.start, VA.en, CT.en)
  blocks::Multiplexer wo;              // WO: OUT.we gated off while COSN is busy
  blocks::Multiplexer msl;             // MSL: status `more` = CT ≠ 0 or COSN busy
  blocks::Multiplier mul3, mul4, mul5; // MUL3–MUL5: W·ks for R, G, B
  blocks::Sink out;                    // OUT: W per pixel
  Trio<blocks::Sink> outs;             // OUTS: R, G, B per pixel
};

} // namespace hwsim::figures
