// What every specular-model device of chapter 3 shares (Figs. 3.6, 3.7 and
// the models beside them: exact cos^n, Lyon's, Schlick's): the pins cos γ,
// n and ks·I_light for R, G, B, and the colour stage RG3–RG5 / MUL3–MUL5
// that turns the model's W into the R, G, B specular intensities, and the
// operand registers' wiring of the microcoded ones (Figs. 3.6, 3.7, Schlick).
#pragma once

#include "blocks/figures/device.hpp"
#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/multiplier.hpp"
#include "blocks/primitives/register.hpp"

#include <string>

namespace hwsim::microcode {
class Sequencer;
}

namespace hwsim::figures {

class SpecularModel : public Device {
public:
  int frac_bits() const { return frac_; }
  int n_bits() const { return nbits_; }
  unsigned n_max() const { return (1u << nbits_) - 1; }
  /// The W word the colour stage multiplies.
  const Signal& w_word() const { return *w_; }
  /// cos γ's word, s2.F; ks·I_light's, u1.F.
  static Format cos_format(int frac) { return Format::s(2 + frac, frac); }
  static Format ks_format(int frac) { return Format::u(1 + frac, frac); }
  /// Inside a parent: cos γ from `cos`, one pixel on each of the parent's
  /// `strobe` — RG1 ← cos on it, for a model with a load stage (Cosn runs
  /// its unit instead).
  virtual void cos_stream(const Signal& cos, const Signal& strobe);
  /// Inside a parent: the start of the load stage's program.
  void start_on(const Signal& go);

protected:
  /// `fw` is the format of the W word the colour stage multiplies. At the
  /// top of a simulator, or inside a parent module on its `clk`, keeping
  /// the pins.
  template <class Place>
  SpecularModel(Place& place, std::string name, const Signal* clk, int frac, int n_bits, Format fw);
  /// Wires the load program's sequencer `seq` and the operand registers
  /// RG1 (cos γ) and RG2 (n), both loaded on its RG.en, which it returns.
  /// Alone, the sequencer starts on the start pin and RG1 takes the cos γ
  /// pin; inside a parent, cos_stream() and start_on() wire them.
  const Signal& load_stage(microcode::Sequencer& seq, blocks::Register& rg1, blocks::Register& rg2);
  /// Wires MUL3–MUL5 to the W word and RG3–RG5 to their load enable.
  void colour_stage(const Signal& w, const Signal& load);

private:
  int frac_;
  int nbits_;

public:
  Signal cos_gamma;                    // cos γ = N·H, from the cos γ block (Fig. 3.2)
  Signal n;                            // the specular exponent
  Signal ks_r, ks_g, ks_b;             // ks·I_light for R, G, B
  blocks::Constant zero;               // tie-off 0
  blocks::Constant one;                // tie-off 1
  blocks::Register rg3, rg4, rg5;      // RG3–RG5: ks·I_light for R, G, B
  blocks::Multiplier mul3, mul4, mul5; // W · RG3, W · RG4, W · RG5

private:
  const Signal* w_ = nullptr;
  blocks::Register* rg1_ = nullptr;     // load_stage's
  microcode::Sequencer* seq_ = nullptr; // load_stage's
};

} // namespace hwsim::figures
