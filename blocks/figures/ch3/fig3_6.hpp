// Fig. 3.6 — the cosine-quadratic specular distribution
// W = ((n/2)(cos γ − 1) + 1)², zero beyond cos γ = 1 − 2/n, and the R, G, B
// specular intensities W·ks·I_light. One parameterised device for the whole
// family W = max(0, 1 − a(n)(1 − cos γ))^k: Fig. 3.7's a = 7n/16 (one more
// adder) and Lyon's a = n/k, k = 4, 8 (more squarers) are constructor
// arguments, not copies. RG1–RG5 load on the start clock; everything after
// them is combinational: one clock per pixel.
#pragma once

#include "blocks/figures/ch3/specular_model.hpp"
#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/comparator.hpp"
#include "blocks/primitives/key_block.hpp"
#include "blocks/primitives/multiplexer.hpp"
#include "blocks/primitives/prom.hpp"
#include "blocks/primitives/wired_shift.hpp"
#include "microcode/sequencer.hpp"

#include <memory>

namespace hwsim::figures {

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

  struct Config {
    Variant variant = Variant::fig3_6;
    int frac = 16;              ///< F
    int n_bits = 8;             ///< the exponent's width (the clamp PROM's depth)
    bool prom_clamp = true;     ///< the figure's PROM + CMP, or Sm2's sign (fig3_6.cpp)
    microcode::Program program; ///< assembled against the control word it declares (microcode/specular_load.uc)
  };

  /// Alone, on its own pins.
  Fig3_6(Simulator& sim, std::string name, const Config& c) : Fig3_6(sim, std::move(name), nullptr, c) {}
  /// Inside `parent` on its clock, the pins kept: the parent streams cos γ
  /// into RG1 (cos_stream) and starts the load of RG2–RG5 (start_on).
  Fig3_6(Module& parent, std::string name, const Signal& clk, const Config& c)
      : Fig3_6(parent, std::move(name), &clk, c) {}

  /// The clamp PROM's word for exponent n (raw, in cos γ's format with F
  /// fraction bits): the largest cos γ word strictly below 1 − 1/a(n), so that
  /// CMP's "cos γ > word" is exactly "cos γ ≥ 1 − 1/a(n)".
  static i128 boundary_below(Lobe l, unsigned n, int frac);

private:
  template <class Place> Fig3_6(Place& place, std::string name, const Signal* clk, const Config& c);
  Variant variant_;
  Lobe lobe_;

public:
  blocks::Register rg1;                           // RG1: cos γ
  blocks::Register rg2;                           // RG2: n
  blocks::Constant k1;                            // the wired 1.0
  blocks::Adder sm1;                              // Sm1: cos γ − 1
  blocks::WiredShift nsh;                         // n/2 (N2), n/4 (N4), n/8 (N8): a wired shift of RG2
  std::unique_ptr<blocks::WiredShift> n16;        // Fig. 3.7: n/16, a wired shift of RG2
  std::unique_ptr<blocks::Adder> sm3;             // Fig. 3.7: n/2 − n/16 = 7n/16
  blocks::Multiplier mul1;                        // MUL1: a(n)·(cos γ − 1)
  blocks::Adder sm2;                              // Sm2: t = a(n)(cos γ − 1) + 1; its sign is the clamp test
  blocks::Multiplier mul2;                        // MUL2: t²
  std::unique_ptr<blocks::Multiplier> mul6, mul7; // Lyon: t⁴, t⁸
  std::unique_ptr<blocks::Prom> prom;             // clamp=prom: boundary words by n
  std::unique_ptr<blocks::Comparator> cmp;        // clamp=prom: cos γ (RG1) > boundary word
  std::unique_ptr<blocks::KeyBlock> bk;           // clamp=prom: BK passes W or 0
  std::unique_ptr<blocks::Constant> w0;           // clamp=sign: the 0 word
  std::unique_ptr<blocks::Multiplexer> bk_sign;   // clamp=sign: BK as W / 0 selected by Sm2's sign
  microcode::Sequencer seq;                       // SEQ: uPC + CROM (microcode/specular_load.uc)
};

} // namespace hwsim::figures
