// Fig. 2.5 — 1/sqrt(2 + z) by a polynomial: register Rg1 holds z;
// multipliers ⊗1, ⊗2 (MUL1, MUL2) and adders Sm1, Sm3 form
// (c2·z + c1)·z + c0 in Horner form (docs/THESIS.md §3.1, §3.3.2). One clock.
//
// InvSqrtPoly is the polynomial itself, a plain Module so that Fig. 2.6 (and
// through it Fig. 2.7) instantiates the same netlist; Fig2_5 is the figure's
// device around it: the host's z, the one-instruction sequencer, POLY.
//
// Domain. The thesis fits the polynomial on z ∈ [√2, 2] — pair angles up to
// 45° (z = 2 cos ψ), every halving but the first of a span up to 90°. The
// first halving of a wider span has z = 2 cos ψ ∈ [0, √2), where the
// thesis's polynomial does not hold (at z = 0, ψ = 90°, thesis-2 gives 0.681
// for 0.7071: −3.7 %). The device's `wide` option adds three pieces fitted
// here (minimax relative, the main set's degree) on [0, 0.5], [0.5, 1],
// [1, √2]: comparator CmpZ picks the piece, and the coefficients come from
// PROMs KC0–KC2 addressed by it (as Fig. 3.3 does for arccos) instead of
// wired constants C0–C2. Fig. 2.7 uses it for the first halving of a span.
//
// Accuracy (defaults: coeffs=thesis-2, F = 16). y is within the set's own
// error plus at most 0.31 LSB of an F-bit word (fig2_5.cpp). The thesis's
// printed sets cannot meet their claims, whatever the widths: thesis-1 errs
// by 1.13·10⁻³ (claim 5·10⁻⁴; no line does better than 6.1·10⁻⁴), thesis-2 by
// 1.0·10⁻³ at z = 2 (claim 2·10⁻⁵ — the unrounded Chebyshev fit's error; the
// rounding to three decimals costs fifty times that). Fitted sets
// (chebyshev-2, minimax-abs-2, minimax-rel-2) reach 2.0–2.2·10⁻⁵, i.e. about
// 1.4 LSB at F = 16; `hwsim sweep fig2_5` prints every distinct set.
#pragma once

#include "blocks/figures/device.hpp"
#include "blocks/numerics/approx.hpp"
#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/interval_comparator.hpp"
#include "blocks/primitives/multiplier.hpp"
#include "blocks/primitives/prom.hpp"
#include "blocks/primitives/register.hpp"
#include "microcode/sequencer.hpp"

#include <memory>
#include <vector>

namespace hwsim::figures {

class InvSqrtPoly final : public Module {
public:
  /// One piece of the polynomial: a0..ad on [lo, hi].
  struct Piece {
    double lo, hi;
    std::vector<double> a;
  };
  /// The pieces a device evaluates: the main set on [√2, 2] alone, or with
  /// `wide` the three fitted pieces below √2 first (ascending).
  static std::vector<Piece> pieces(const std::vector<double>& main, bool wide);
  /// Word format of the coefficients, the Horner partial sums and y:
  /// s2.(F+4) — |c| < 2 for every set and piece, and 4 guard bits so the
  /// chain's three roundings (≤ 3·2^−(F+5)) stay below a fifth of an LSB of
  /// the F-bit normal that y scales.
  static Format coeff_format(int frac) { return Format::s(frac + 6, frac + 4); }

  /// `z`: the word Rg1 loads when `en` is high (any format with 3 integer
  /// bits or fewer: s3.(F+3) in Fig. 2.6); `main`: a0..ad (d = 1 or 2).
  InvSqrtPoly(Module& parent, std::string name, const Signal& clk, const Signal& z, const Signal& en,
              const std::vector<double>& main, bool wide, int frac);

  int degree() const { return degree_; }
  bool wide() const { return cmpz != nullptr; }
  const std::vector<Piece>& piece_list() const { return pieces_; }
  /// y ≈ 1/sqrt(2 + z) for the z in Rg1 (Sm3's sum).
  const Signal& y() const { return sm3->sum; }
  /// The coefficient word c_j in force (a constant, or the PROM's output).
  const Signal& coef(int j) const;

private:
  int degree_;
  std::vector<Piece> pieces_;

public:
  blocks::Constant zero;                            // tie-off 0
  blocks::Register rg1;                             // Rg1: z
  std::unique_ptr<blocks::IntervalComparator> cmpz; // CmpZ: piece of z (wide only)
  std::vector<std::unique_ptr<blocks::Constant>> c; // C0..Cd: wired coefficients (one piece)
  std::vector<std::unique_ptr<blocks::Prom>> kc;    // KC0..KCd: coefficients by piece (wide)
  std::unique_ptr<blocks::Multiplier> mul1;         // ⊗1 (MUL1): c2·z (degree 2 only)
  std::unique_ptr<blocks::Adder> sm1;               // Sm1: c2·z + c1 (degree 2 only)
  std::unique_ptr<blocks::Multiplier> mul2;         // ⊗2 (MUL2): (…)·z
  std::unique_ptr<blocks::Adder> sm3;               // Sm3: … + c0 = y
};

class Fig2_5 final : public Device {
public:
  struct Config {
    std::vector<double> coeffs; ///< the main set a0..ad on [√2, 2]
    bool wide = false;          ///< the fitted pieces below √2 too (InvSqrtPoly)
    int frac = 16;              ///< F
    microcode::Program program; ///< assembled against the control word it declares
  };

  Fig2_5(Simulator& sim, std::string name, const Config& c);

  Signal z;                 // the argument (held by the host)
  microcode::Sequencer seq; // SEQ: one instruction, Rg1.en
  InvSqrtPoly poly;         // POLY: the polynomial
};

} // namespace hwsim::figures
