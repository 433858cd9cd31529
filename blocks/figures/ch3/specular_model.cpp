// The specular models' shared pins and colour stage. Formats (the defaults,
// F = frac_bits = 16):
//  - cos γ s2.F: sign, the integer 1 (cos γ = 1 must be exact: W(1) = 1),
//    F fraction bits — 18 bits, one FPGA multiplier operand;
//  - n u8.0 (n_bits = 8): exponents 1…255 — enough for the analyses' n ≤ 200;
//    n_bits = 10 allows up to 1023 (the clamp PROM's depth follows);
//  - ks·I_light u1.F: an intensity in [0, 1], never negative, the 1 exact;
//  - the R, G, B products u1.F, rounded to nearest even, saturating (a
//    negative W — only for inputs outside the domain — gives 0, as Phong's
//    max(0, ·) does).
#include "blocks/figures/ch3/specular_model.hpp"

#include "microcode/sequencer.hpp"

#include <stdexcept>

namespace hwsim::figures {

template <class Place>
SpecularModel::SpecularModel(Place& place, std::string name, const Signal* clk_in, int frac, int n_bits, Format fw)
    : Device(place, std::move(name), clk_in, nullptr, Pins::keep), frac_(frac), nbits_(n_bits),
      cos_gamma(*this, "cos_gamma", cos_format(frac_)), n(*this, "n", Format::u(nbits_, 0)),
      ks_r(*this, "ks_r", ks_format(frac_)), ks_g(*this, "ks_g", ks_format(frac_)),
      ks_b(*this, "ks_b", ks_format(frac_)), zero(*this, "ZERO", Format::bit(), 0), one(*this, "ONE", Format::bit(), 1),
      rg3(*this, "RG3", ks_format(frac_)), rg4(*this, "RG4", ks_format(frac_)), rg5(*this, "RG5", ks_format(frac_)),
      mul3(*this, "MUL3", fw, ks_format(frac_), ks_format(frac_), Quant::round_half_even, Overflow::saturate),
      mul4(*this, "MUL4", fw, ks_format(frac_), ks_format(frac_), Quant::round_half_even, Overflow::saturate),
      mul5(*this, "MUL5", fw, ks_format(frac_), ks_format(frac_), Quant::round_half_even, Overflow::saturate) {
  for (Signal* s : {&cos_gamma, &n, &ks_r, &ks_g, &ks_b}) s->set_external();
}

template SpecularModel::SpecularModel(Simulator&, std::string, const Signal*, int, int, Format);
template SpecularModel::SpecularModel(Module&, std::string, const Signal*, int, int, Format);

const Signal& SpecularModel::load_stage(microcode::Sequencer& seq, blocks::Register& rg1, blocks::Register& rg2) {
  const Signal& load = seq.control("RG.en");
  rg1_ = &rg1;
  seq_ = &seq;
  seq.clk(clk);
  // clang-format off
  rg1.clk(clk); rg1.clr(zero.y);
  if (!parent()) {
    seq.start(start());
    rg1.d(cos_gamma);
    rg1.en(load);
  }
  rg2.clk(clk); rg2.d(n); rg2.en(load); rg2.clr(zero.y);
  // clang-format on
  return load;
}

void SpecularModel::cos_stream(const Signal& cos, const Signal& strobe) {
  if (rg1_ == nullptr) throw std::logic_error(path() + ": no load stage to stream cos γ into");
  rg1_->d(cos);
  rg1_->en(strobe);
}

void SpecularModel::start_on(const Signal& go) {
  if (seq_ == nullptr) throw std::logic_error(path() + ": no load program to start");
  seq_->start(go);
}

void SpecularModel::colour_stage(const Signal& w, const Signal& load) {
  w_ = &w;
  blocks::Register* rg[] = {&rg3, &rg4, &rg5};
  blocks::Multiplier* mul[] = {&mul3, &mul4, &mul5};
  const Signal* ks[] = {&ks_r, &ks_g, &ks_b};
  for (int i = 0; i < 3; ++i) {
    // clang-format off
    rg[i]->clk(clk); rg[i]->d(*ks[i]); rg[i]->en(load); rg[i]->clr(zero.y);
    mul[i]->a(w); mul[i]->b(rg[i]->q); mul[i]->clk(clk);
    // clang-format on
  }
}

} // namespace hwsim::figures
