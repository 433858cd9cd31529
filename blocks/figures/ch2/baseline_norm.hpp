// The conventional hardware the thesis compares against (docs/THESIS.md §3.1, "the
// traditional way: divide by sqrt(x² + y² + z²)"): the normal interpolated
// linearly along the span, v = N_a + t(N_b − N_a) with t = i/(m − 1) by
// forward differences (v += Δv a clock), then normalised per pixel by a
// reciprocal square root as real hardware computes it — a PROM seed after a
// leading-zero (even-shift) normalisation of |v|², refined by Newton–Raphson
// steps y ← y(3 − x y²)/2. One pixel a clock. Microcoded
// (microcode/baseline_norm.uc).
//
// Normaliser is the per-pixel block as a reusable device (baseline_specular
// uses it too): give it v (any signed format), get n = v/|v| in s2.F.
//
// Clocks: m + 2 per span (set-up, one per pixel, done). The per-pixel path
// is combinational and deep — squares, PROM, two Newton–Raphson steps of
// three multipliers each, the output multipliers: seven multipliers in
// series — so real hardware pipelines it (same throughput, a few clocks of
// latency); the clock counts here are throughput.
//
// Accuracy (defaults: seed_bits = 6, nr = 2, F = 16): | |n| − 1 | ≤ 0.8 LSB
// and the direction within 0.0015° of normalize(N_a + t(N_b − N_a)); one step
// leaves 3.5·10⁻⁴ (23 LSB), a third adds nothing at 16 bits (the rounding
// floor 2^−(F+4) is reached). tests/blocks/ch2_norm_test.cpp derives ε per step.
#pragma once

#include "blocks/figures/ch2/span_normals.hpp"
#include "blocks/figures/trio.hpp"
#include "blocks/primitives/accumulating_adder.hpp"
#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/counter.hpp"
#include "blocks/primitives/interval_comparator.hpp"
#include "blocks/primitives/multi_operand_adder.hpp"
#include "blocks/primitives/multiplexer.hpp"
#include "blocks/primitives/multiplier.hpp"
#include "blocks/primitives/prom.hpp"
#include "blocks/primitives/sink.hpp"
#include "blocks/primitives/wired_shift.hpp"
#include "microcode/sequencer.hpp"

#include <array>
#include <memory>
#include <vector>

namespace hwsim::figures {

/// One Newton–Raphson step for 1/sqrt(x): y' = y·(3/2 − x y²/2). MUL1 y²,
/// MUL2 x·y², H the halving by wiring, Sm 3/2 − x y²/2, MUL3 the product.
/// y and y' in u2.G (y ∈ (1, 2] for x ∈ [1/4, 1)); products round half-even.
class NewtonStep final : public Module {
public:
  NewtonStep(Module& parent, std::string name, const Signal& clk, const Signal& y, const Signal& x, int g);
  const Signal& y_next() const { return mul3.p; }

  blocks::Constant zero, one; // tie-offs
  blocks::Constant c15;       // 3/2
  blocks::Multiplier mul1;    // MUL1: y²
  blocks::Multiplier mul2;    // MUL2: x·y²
  blocks::WiredShift h;       // H: x·y²/2 by wiring
  blocks::Adder sm;           // Sm: 3/2 − x·y²/2
  blocks::Multiplier mul3;    // MUL3: y·(3/2 − x·y²/2)
};

/// n = v/|v| for one vector a clock (combinational). Formats (F = frac, G = F + 4):
///   x = |v|²        u3.G      SQ.x–z square, Sm sums (saturating: |v|² < 8)
///   x' = x·4^j      u0.(G+4)  LZ picks the even shift that brings x into
///                             [1/4, 1) (j = 3…−2 covers x ∈ [2^−8, 8)); the
///                             4 extra bits keep the right shifts exact
///   y₀ (PROM)       u2.G      2^k words: cell [i/2^k, (i+1)/2^k) holds the
///                             constant of least relative error over it,
///                             2/(√a + √b); relative error ≤ 2^−k at x' = 1/4
///   y after NR      u2.G      ε → (3/2)ε² per step
///   y = y'·2^j      u5.(G+2)  MXY: the shift back, by wiring
///   n = v·y         s2.F      MUL.x–z round half-even, saturate
class Normaliser final : public Module {
public:
  Normaliser(Module& parent, std::string name, const Signal& clk, std::array<const Signal*, 3> v, int frac,
             int seed_bits, int nr_steps);
  const Signal& n(std::size_t i) const { return mul[i].p; }
  int seed_bits() const { return seed_bits_; }
  int steps() const { return static_cast<int>(nr.size()); }
  /// PROM word for cell i of 2^k (the seed's value in double).
  static double seed_value(int k, std::size_t i);
  /// The shift exponents per LZ code: x' = x·4^j, y = y'·2^j.
  static constexpr int kShift[6] = {3, 2, 1, 0, -1, -2};

private:
  int seed_bits_;

public:
  Trio<blocks::Multiplier> sq;                         // SQ: v_i²
  blocks::MultiOperandAdder sm;                        // Sm: x = |v|²
  blocks::IntervalComparator lz;                       // LZ: which even shift (leading-zero count / 2)
  blocks::WiredShift lzs;                              // LZS: the code without its sign bit
  std::vector<std::unique_ptr<blocks::WiredShift>> xs; // X0–X5: x·4^j by wiring
  blocks::Multiplexer mxx;                             // MXX: x'
  blocks::WiredShift adr;                              // ADR: the top k bits of x'
  blocks::Prom prom;                                   // PROM: y₀
  std::vector<std::unique_ptr<NewtonStep>> nr;         // NR1…: refinements
  std::vector<std::unique_ptr<blocks::WiredShift>> ys; // Y0–Y5: y'·2^j by wiring
  blocks::Multiplexer mxy;                             // MXY: y
  Trio<blocks::Multiplier> mul;                        // MUL: n = v·y
};

class BaselineNorm final : public SpanNormals {
public:
  struct Config {
    int frac = 16;              ///< F
    int seed_bits = 6;          ///< the PROM seed's address bits k
    int nr = 2;                 ///< Newton–Raphson steps
    microcode::Program program; ///< assembled against the control word it declares
  };
  static Format unit(int f) { return SpanNormals::unit(f); }
  /// v and Δv: s3.(F+10), so m − 1 ≤ 255 additions of a rounded Δv stay
  /// within 255·2^−(F+11) = 0.12 LSB.
  static Format v_format(int f) { return Format::s(f + 13, f + 10); }
  static Format t_format(int f) { return Format::u(f + 11, f + 10); }

  /// Alone, on its own pins (`sim`), or inside a parent on its clock and
  /// start (`{parent, clk, start}`: Fig. 4.10's BVNT).
  BaselineNorm(const Placement& at, std::string name, const Config& c);

  blocks::Constant zero, one;         // tie-offs
  microcode::Sequencer seq;           // SEQ
  blocks::Constant one9;              // 1, for m − 1
  blocks::Adder decm;                 // DECM: m − 1
  blocks::Prom prom;                  // PROM: Δt = 1/(m − 1)
  blocks::Counter ct;                 // CT: pixels left after this one
  Trio<blocks::Adder> smd;            // SmD: N_b − N_a
  Trio<blocks::Multiplier> muld;      // MULD: Δv = (N_b − N_a)·Δt
  Trio<blocks::WiredShift> naw;       // NAW: N_a on v's wider bus
  Trio<blocks::AccumulatingAdder> va; // VA: v, += Δv a clock
  Trio<blocks::WiredShift> vt;        // VT: v cut to F + 4 fraction bits for the normaliser
  Normaliser norm;                    // NORM
  Trio<blocks::Sink> out;             // OUT
};

/// BaselineNorm's interpolator, which BaselineSpecular shares, in a
/// device's members of these names: per lane, SmD = N_b − N_a, MULD: Δv =
/// SmD·Δt (the PROM's word), NAW: N_a on v's bus, VA: v ← N_a on SEQ's
/// VA.load, v += Δv on `en`, and VT: v for the normaliser.
template <class D> void wire_interpolator(D& d, const Signal& en) {
  const Signal* na[] = {&d.nax, &d.nay, &d.naz};
  const Signal* nb[] = {&d.nbx, &d.nby, &d.nbz};
  for (std::size_t i = 0; i < 3; ++i) {
    // clang-format off
    d.smd[i].a(*nb[i]); d.smd[i].b(*na[i]); d.smd[i].subtracts(d.one.y);
    d.muld[i].clk(d.clk); d.muld[i].a(d.smd[i].sum); d.muld[i].b(d.prom.data);
    d.naw[i].x(*na[i]);
    d.va[i].clk(d.clk); d.va[i].d(d.muld[i].p); d.va[i].ld(d.naw[i].y);
    d.va[i].load(d.seq.control("VA.load")); d.va[i].en(en);
    d.va[i].clr(d.zero.y); d.va[i].sub(d.zero.y);
    // clang-format on
    d.vt[i].x(d.va[i].q);
  }
}

} // namespace hwsim::figures
