// Fig. 2.7 — adaptive normalisation of a span (docs/THESIS.md §3.3.3): the span is
// halved by the Fig. 2.6 device until the error estimate d(1/2^k) of
// linearly interpolating a segment is below the threshold d; the linear
// interpolators then fill each segment from its end normals. Microcoded
// (microcode/fig2_7.uc).
//
// The figure's blocks, and what each is here:
//   normalisation (Fig. 2.6)  NORM: Bisector; its Rg3 and Rg2 hold the current
//                             segment's ends L and R, Rg1 their z
//   registers                 STK: a LIFO of right ends still to visit, each
//                             with the number of halvings its segment needs;
//                             Rg3/Rg2 are the working pair
//   segment lengths           RgDu: the pixel step per segment, Δt·2^k — a
//                             shift register (one left shift per level), from
//                             PROM: Δt = 1/(m − 1)
//   error estimate            SmE1, E3, E5, SmE2 → RgE: (2 − z₀)·5/32, computed
//                             once from the span's z₀ and shifted right two
//                             bits per level (E2)
//   comparison                CMP: E < d, with MxC forcing "stop" when every
//                             pixel falls on a segment end (CMPD: Du = 1)
//   linear interpolators      LI: N = L + s·(R − L) per pixel, s in RgS
//
// The error estimate. A segment of angle θ interpolated linearly falls
// short of unit length by at most 1 − cos(θ/2) (at its middle; the
// appendix's `1 − sqrt(2 + z)/2` is the same number), and
// 1 − cos(θ/2) ≤ θ²/8 — which is exactly ÷4 per halving, the thesis's
// "d(1/2^i)/d(1/2^{i+1}) ≈ 4". With 2 − z₀ = 4 sin²(ψ/2) and
// (ψ/2)/sin(ψ/2) ≤ 1.111 up to ψ = 90°, ψ²/8 ≤ (5/32)(2 − z₀): so
// E_k = (5/32)(2 − z₀)/4^k bounds the true shortfall of every level on spans
// up to 90°, and overestimates it by at most 25 % (small angles). Because
// every segment of a level spans the same angle ψ/2^k, one estimate serves
// the whole level and the subdivision depth K is uniform.
//
// Pixels. Pixel i sits at t = i/(m − 1) for any m (docs/THESIS.md §5.6); there is no
// extension to a power of two. In segment units u = t·2^K = i·Δt·2^K, so the
// pixel loop adds RgDu to RgS each pixel and moves to the next segment when
// s reaches 1 (s − 1 carries the remainder). The appendix's code instead
// extends a span of m − 1 intervals to the next power of two through
// normalize(N_a + (N_b − N_a)·M/(m − 1)) (it omits the + N_a), which does not
// lie at the proportional angle: `hwsim sweep fig2_7` shows what that costs.
// When m − 1 = 2^k the level-k segment ends are the pixels themselves
// (Du = 1 exactly): deeper halving cannot help and the depth stops there.
// Otherwise only E < d stops it, so a short span at a wide angle may have
// segments shorter than a pixel step; a segment with no pixel is skipped.
//
// The first halving. For ψ > 45° the first pair's z₀ < √2 lies outside the
// thesis's polynomial; domain=wide (the default) evaluates it with the fitted
// pieces of InvSqrtPoly, domain=thesis with the thesis's polynomial
// extrapolated (a warning, and its cost in the sweep).
//
// Clocks (microcode/fig2_7.uc): m + 5 for K = 0, and
// m + 2K + 4·2^K + 2^(K−1) otherwise — set-up, a test and a shift per level,
// one halving per inner node of the segment tree, three clocks of walking per
// segment, one per pixel. With d = 0.02 a 90° span has K = 2: m + 22 clocks
// (1.09 per pixel at m = 256, 2.4 at m = 16). The combinational path of a
// halving is four multipliers deep (DOT, ⊗1, ⊗2, MUL3), of a pixel one (LI).
//
// Accuracy (defaults: d = 0.02, coeffs=thesis-2, domain=wide, F = 16). The
// hardware stays within 2 LSB of the scheme's own approximation (the same
// algorithm in double; derived and checked in tests/blocks/ch2_norm_test.cpp), and
// the direction within 0.06° of the slerp normal. The length cannot meet
// | |N| − 1 | ≤ 2 LSB: the threshold d is by design the shortfall it allows
// (1 − cos(θ/2) of a segment of angle θ, up to 1.9·10⁻² at d = 0.02), and the
// bisection polynomial's own length error ρ compounds over the halvings to
// at most ρ/(1 − 2/(2 + √2)) ≈ 2.4ρ (thesis-2: ρ = 2.0·10⁻³, measured
// 3.4·10⁻³ at d = 0.001; minimax-rel-2: 8·10⁻⁴ at d = 0.001, 1.5·10⁻⁴ at
// d = 10⁻⁴, still 10 LSB).
#pragma once

#include "blocks/figures/ch2/fig2_6.hpp"
#include "blocks/figures/ch2/span_normals.hpp"
#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/comparator.hpp"
#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/counter.hpp"
#include "blocks/primitives/multiplexer.hpp"
#include "blocks/primitives/multiplier.hpp"
#include "blocks/primitives/prom.hpp"
#include "blocks/primitives/register.hpp"
#include "blocks/primitives/sink.hpp"
#include "blocks/primitives/wired_shift.hpp"
#include "microcode/sequencer.hpp"

#include <memory>
#include <vector>

namespace hwsim::figures {

/// STK, the "registers" block: a LIFO of `depth` entries {x, y, z, lvl}
/// built as a shift register (push shifts every entry down one, pop up one,
/// zeros enter at the bottom); entry E0 is the top.
class SegmentStack final : public Module {
public:
  class Entry final : public Module {
  public:
    Entry(Module& parent, std::string name, Format fv, Format fl);
    blocks::Register x, y, z, lvl;      // the stored right end and its level
    blocks::Multiplexer mx, my, mz, ml; // 0: from above (push), 1: from below (pop)
  };

  SegmentStack(Module& parent, std::string name, int depth, const Signal& clk, Signals3 push_v, const Signal& push_lvl,
               const Signal& en, const Signal& pop);
  const Signal& top(std::size_t i) const;
  const Signal& top_level() const { return e.front()->lvl.q; }

  blocks::Constant zero;                 // tie-off 0 (clears)
  blocks::Constant zv, zl;               // zeros entering at the bottom
  std::vector<std::unique_ptr<Entry>> e; // E0 (top) … E{depth−1}
};

/// LI, the linear interpolators: N = L + s·(R − L) per component. SN keeps
/// s's top F + 4 fraction bits (s ∈ [0, 1] whenever a pixel is written; the
/// dropped wires cost ≤ |R − L|·2^−(F+4) < 0.1 LSB), SmD forms R − L (exact,
/// s3.F), MUL the product rounded half-even to s2.F, Sm adds L (saturating).
class LinearInterpolator final : public Module {
public:
  LinearInterpolator(Module& parent, std::string name, const Signal& clk, Signals3 l, Signals3 r, const Signal& s,
                     int frac);
  const Signal& n(std::size_t i) const { return sm[i].sum; }

  blocks::Constant zero, one;   // tie-offs
  blocks::WiredShift sn;        // SN: s on F + 4 fraction bits, by wiring
  Trio<blocks::Adder> smd;      // SmD: R − L
  Trio<blocks::Multiplier> mul; // MUL: s·(R − L)
  Trio<blocks::Adder> sm;       // Sm: L + s·(R − L)
};

class Fig2_7 final : public SpanNormals {
public:
  struct Config {
    std::vector<double> coeffs; ///< 1/sqrt(2 + z): a0..ad (Fig. 2.5)
    bool wide = true;           ///< POLY's fitted pieces below √2 (the first halving)
    double d = 0.02;            ///< the threshold of the error estimate (CD's constant)
    int frac = 16;              ///< F
    microcode::Program program; ///< assembled against the control word it declares
  };
  /// E₀ ≤ 5/8 and d ≥ 10⁻⁴ bound the depth: E₇ = (5/8)/4⁷ < 10⁻⁴, so K ≤ 7
  /// and the stack never holds more than 7 entries.
  static constexpr int kStackDepth = 8;
  /// Formats (F = frac_bits): see fig2_7.cpp.
  static Format unit(int f) { return Format::s(f + 2, f); }
  static Format e_format(int f) { return Format::s(f + 10, f + 8); }
  static Format t_format(int f) { return Format::u(f + 11, f + 10); }
  static Format du_format(int f) { return Format::u(f + 18, f + 10); }
  static Format s_format(int f) { return Format::u(f + 19, f + 10); }

  int frac() const { return frac_; }

  /// Alone, on its own pins (`sim`), or inside a parent on its clock and
  /// start (`{parent, clk, start}`: Fig. 4.10's BVNT).
  Fig2_7(const Placement& at, std::string name, const Config& c);

private:
  int frac_;

public:
  blocks::Constant zero, one; // tie-offs
  microcode::Sequencer seq;   // SEQ: uPC + CROM
  // Δt and the pixel count
  blocks::Constant one9; // 1, for m − 1
  blocks::Adder decm;    // DECM: m − 1
  blocks::Prom prom;     // PROM: Δt = 1/(m − 1)
  blocks::Counter ct;    // CT: pixels left after this one
  // the bisection device and its input multiplexers
  Trio<blocks::Multiplexer> mxa; // MxA: N_a | R (Rg2) | L (Rg3)
  Trio<blocks::Multiplexer> mxb; // MxB: N_b | mid (NORM) | STK top
  Bisector norm;                 // NORM: Fig. 2.6 (Rg3 = L, Rg2 = R)
  // error estimate
  blocks::Constant two;      // 2, for 2 − z₀
  blocks::Adder sme1;        // SmE1: 2 − z₀
  blocks::WiredShift e3, e5; // E3, E5: (2 − z₀)/8, (2 − z₀)/32 by wiring
  blocks::Adder sme2;        // SmE2: E₀ = (2 − z₀)·5/32
  blocks::WiredShift e2;     // E2: E/4 by wiring
  blocks::Multiplexer mxe;   // MxE: E₀ | E/4
  blocks::Register rge;      // RgE: error estimate of the current level
  // segment lengths
  blocks::WiredShift dtw;   // DTW: Δt on Du's wider bus
  blocks::WiredShift du2;   // Du2: 2·Du by wiring
  blocks::Multiplexer mxdu; // MxDu: Δt | 2·Du
  blocks::Register rgdu;    // RgDu: pixel step per segment, Δt·2^k
  blocks::Constant duone;   // 1, in Du's format
  blocks::Comparator cmpd;  // CMPD: Du = 1 (every pixel is a segment end)
  // comparison
  blocks::Constant ez, cd; // 0 and the threshold d, in E's format
  blocks::Multiplexer mxc; // MxC: E | 0 (forced stop)
  blocks::Comparator cmp;  // CMP: E < d
  // the walk over the segments
  blocks::Counter ctl;          // CTL: depth K while choosing it, then halvings left
  blocks::Constant one4, zero4; // 1 and 0, 4 bits
  blocks::Adder decl;           // DECL: CTL − 1, the level pushed with R
  blocks::Comparator cmpl;      // CMPL: CTL = 1 (the next halving reaches a leaf)
  SegmentStack stk;             // STK
  blocks::Comparator cmpt;      // CMPT: top entry's level = 0 (a leaf)
  blocks::Counter cts;          // CTS: entries on STK
  // position within the segment
  blocks::Adder sms;           // SmS: s + Du
  blocks::Constant sone, slim; // 1 and 1 − 2^−T
  blocks::Adder sms1;          // SmS1: s − 1
  blocks::Multiplexer mxs;     // MxS: s + Du | s − 1
  blocks::Register rgs;        // RgS: s
  blocks::Comparator cmps;     // CMPS: s ≥ 1 (no pixel left in this segment)
  blocks::Comparator cmpn;     // CMPN: s + Du < 1 (the next pixel is in this segment)
  LinearInterpolator li;       // LI
  Trio<blocks::Sink> out;      // OUT: the pixel normals, one a clock
};

} // namespace hwsim::figures
