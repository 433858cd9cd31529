// Fig. 3.6 — the cosine-quadratic specular distribution
// W = ((n/2)(cos γ − 1) + 1)², zero beyond cos γ = 1 − 2/n, and the R, G, B
// specular intensities W·ks·I_light. One parameterised device for the whole
// family W = max(0, 1 − a(n)(1 − cos γ))^k: Fig. 3.7's a = 7n/16 (one more
// adder) and Lyon's a = n/k, k = 4, 8 (more squarers) are constructor
// arguments, not copies. RG1–RG5 load on the start clock; everything after
// them is combinational: one clock per pixel.
#pragma once

#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/comparator.hpp"
#include "blocks/primitives/key_block.hpp"
#include "blocks/primitives/multiplexer.hpp"
#include "blocks/primitives/prom.hpp"
#include "blocks/figures/ch3/specular_model.hpp"
#include "blocks/primitives/wired_shift.hpp"

#include <memory>

namespace hwsim::schematics {

class Fig3_6 final : public SpecularModel {
public:
  enum class Variant {
    fig3_6, ///< k = 2, a = n/2 (Fig. 3.6)
    fig3_7, ///< k = 2, a = 7n/16 = n/2 − n/16 (Fig. 3.7)
    lyon4,  ///< k = 4, a = n/4 (Lyon)
    lyon8,  ///< k = 8, a = n/8 (Lyon)
  };
  /// W = max(0, 1 − a(n)(1 − c))^k with a(n) = n·num/den.
  struct Lobe {
    int k, num, den;
  };
  static Lobe lobe_of(Variant v);

  Fig3_6(Simulator& sim, const Params& p, Variant v);
  static const Info& static_info(Variant v);
  const Info& info() const override { return static_info(variant_); }
  double model(double c, double n) const override;
  /// 1 − 1/a(n): 1 − 2/n (Fig. 3.6), 1 − 16/(7n) (Fig. 3.7), 1 − k/n (Lyon).
  double clamp_cos(double n) const override;
  microcode::Sequencer* sequencer() override { return &seq; }
  std::map<std::string, std::string> parameters() const override;
  /// The two clamps side by side: their rows come out identical.
  std::pair<std::string, std::vector<std::string>> sweep_variants() const override {
    return {"clamp", {"prom", "sign"}};
  }
  /// The clamp PROM's word for exponent n (raw, in cos γ's format with F
  /// fraction bits): the largest cos γ word strictly below 1 − 1/a(n), so that
  /// CMP's "cos γ > word" is exactly "cos γ ≥ 1 − 1/a(n)".
  static i128 boundary_below(Lobe l, unsigned n, int frac);
  const std::string& clamp() const { return clamp_; }

private:
  std::string w_meaning() const override;
  Variant variant_;
  Lobe lobe_;
  std::string clamp_;

public:
  blocks::Register rg1;       // RG1: cos γ
  blocks::Register rg2;       // RG2: n
  blocks::Constant k1;        // the wired 1.0
  blocks::Adder sm1;          // Sm1: cos γ − 1
  blocks::WiredShift nsh;     // n/2 (N2), n/4 (N4), n/8 (N8): a wired shift of RG2
  std::unique_ptr<blocks::WiredShift> n16; // Fig. 3.7: n/16, a wired shift of RG2
  std::unique_ptr<blocks::Adder> sm3;      // Fig. 3.7: n/2 − n/16 = 7n/16
  blocks::Multiplier mul1;    // MUL1: a(n)·(cos γ − 1)
  blocks::Adder sm2;          // Sm2: t = a(n)(cos γ − 1) + 1; its sign is the clamp test
  blocks::Multiplier mul2;    // MUL2: t²
  std::unique_ptr<blocks::Multiplier> mul6, mul7; // Lyon: t⁴, t⁸
  std::unique_ptr<blocks::Prom> prom;             // clamp=prom: boundary words by n
  std::unique_ptr<blocks::Comparator> cmp;        // clamp=prom: cos γ (RG1) > boundary word
  std::unique_ptr<blocks::KeyBlock> bk;           // clamp=prom: BK passes W or 0
  std::unique_ptr<blocks::Constant> w0;           // clamp=sign: the 0 word
  std::unique_ptr<blocks::Multiplexer> bk_sign;   // clamp=sign: BK as W / 0 selected by Sm2's sign
  microcode::Sequencer seq;                       // SEQ: uPC + CROM (microcode/specular_load.uc)
};

} // namespace hwsim::schematics
