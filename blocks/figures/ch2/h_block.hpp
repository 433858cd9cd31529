// h(r) = 1/sqrt(2(1 + r)), r = N_l·N_p (docs/THESIS.md §3.2): the scale that turns
// N_l + N_p into the unit centre normal N_c of a span. No figure of its own
// in the thesis; built here as a combinational Horner chain (HPoly), a
// centre-normal device around it (CentreNormal: Fig. 2.4's dot product, the
// chain, N_c = h·(N_l + N_p)) that the quadratic span schematics share, and
// the device `h` that exposes the chain alone.
//
// Why combinational: the thesis's own polynomial sub-block (Fig. 2.5) is a
// chain of multipliers ⊗1, ⊗2 and adders Sm1, Sm3, one pair per Horner step;
// h follows it (d pairs for degree d). h is needed once per span, in the
// span's set-up clock, so a microcoded single multiply–add would save d − 1
// multipliers at the price of d − 1 set-up clocks per span (see the report).
#pragma once

#include "blocks/figures/device.hpp"
#include "blocks/numerics/approx.hpp"
#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/multi_operand_adder.hpp"
#include "blocks/primitives/multiplier.hpp"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace hwsim::figures {

/// The quadratic family's word formats, shared by h, fig2_8 and the span
/// devices. F = frac_bits (unit vectors in and out, s2.F); the set-up and
/// the per-pixel sums carry kGuardBits more (X = F + 6) so that the rounding
/// of the dot product, the Horner chain and N_c together stay below 0.15 of
/// an output LSB (derivation in quad_span.hpp).
namespace quad {
inline constexpr int kGuardBits = 6;
} // namespace quad

/// Horner chain for a0 + a1·r + … + ad·r^d (d ≥ 1): coefficients are wired
/// constants C0…Cd; MULk multiplies the running value by r, Smk adds the
/// next coefficient. Every product, constant and partial sum is in `fw`;
/// products round half-even, and all of it saturates (an r outside [−1, 1]
/// must not wrap into a plausible-looking h). For r ∈ [0, 1] the chain is
/// within (2d + 1)·2^−(X+1) of the polynomial (X = fw.frac: d + 1 rounded
/// coefficients and d rounded products, each weighted by r^k ≤ 1).
class HPoly final : public Module {
public:
  HPoly(Module& parent, std::string name, const Signal& clk, const Signal& r, const std::vector<double>& a, Format fw);

  int degree() const { return static_cast<int>(c.size()) - 1; }
  const Signal& h() const { return sm.back()->sum; }

  blocks::Constant zero, one;                           // tie-offs
  std::vector<std::unique_ptr<blocks::Constant>> c;     // C0…Cd, the wired coefficients
  std::vector<std::unique_ptr<blocks::Multiplier>> mul; // MUL1…MULd: running value · r
  std::vector<std::unique_ptr<blocks::Adder>> sm;       // Sm1…Smd: + next coefficient
};

/// N_c = h(N_l·N_p)·(N_l + N_p): MUL1–MUL3 and Sm form r (Fig. 2.4), H forms
/// h(r), SmX–SmZ form S = N_l + N_p (exact) and MULX–MULZ the products h·S,
/// rounded to s2.X. Inputs are unit-vector components (all one format).
class CentreNormal final : public Module {
public:
  CentreNormal(Module& parent, std::string name, const Signal& clk, std::array<const Signal*, 3> nl,
               std::array<const Signal*, 3> np, const std::vector<double>& a, int inner_frac);

  const Signal& r() const { return sm.sum; }
  const Signal& nc(int i) const { return mulc[static_cast<std::size_t>(i)]->p; }

  blocks::Constant zero, one;                              // tie-offs
  blocks::Multiplier mul1, mul2, mul3;                     // N_l,i · N_p,i, rounded to s2.X
  blocks::MultiOperandAdder sm;                            // r = Σ (saturating s2.X)
  HPoly h;                                                 // H: h(r) in s3.X
  blocks::Adder smx, smy, smz;                             // S = N_l + N_p, exact (s3.F)
  std::array<std::unique_ptr<blocks::Multiplier>, 3> mulc; // MULX–MULZ: h·S → N_c (s2.X)
};

/// The device `h`: r in (a pin), h(r) out, through HPoly with the given
/// coefficients. Combinational (0 clocks).
class HBlock final : public Device {
public:
  /// `a`: the coefficients a0..ad; r in s2.F, h in s3.(F + kGuardBits).
  HBlock(Simulator& sim, std::string name, const std::vector<double>& a, int frac);

  Signal r; // the argument N_l·N_p
  HPoly h;  // H: the Horner chain
};

} // namespace hwsim::figures
