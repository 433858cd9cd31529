// Fig. 2.4 netlist. The products round half-even to the output format; the
// sum saturates (it can pass ±1 by rounding, or for non-unit inputs).
#include "blocks/figures/ch2/fig2_4.hpp"

#include <fmt/format.h>

namespace hwsim::figures {

Fig2_4::Fig2_4(Simulator& sim, std::string name, int frac) : Device(sim, std::move(name)) {
  const Format f = Format::s(2 + frac, frac);
  const char* names[2][3] = {{"ax", "ay", "az"}, {"bx", "by", "bz"}};
  for (std::size_t i = 0; i < 3; ++i) a[i] = std::make_unique<Signal>(*this, names[0][i], f);
  for (std::size_t i = 0; i < 3; ++i) b[i] = std::make_unique<Signal>(*this, names[1][i], f);
  for (std::size_t i = 0; i < 3; ++i) a[i]->set_external(), b[i]->set_external();
  build({a[0].get(), a[1].get(), a[2].get()}, {b[0].get(), b[1].get(), b[2].get()}, f, Labels::figure);
}

Fig2_4::Fig2_4(Module& parent, std::string name, const Signal& clk, Signals3 a, Signals3 b, Format fprod, Labels labels)
    : Device(parent, std::move(name), clk) {
  build(a, b, fprod, labels);
}

void Fig2_4::build(Signals3 va, Signals3 vb, Format fprod, Labels labels) {
  if (labels == Labels::vector)
    trio_ = std::make_unique<Trio<blocks::Multiplier>>(*this, "MUL", va[0]->format(), vb[0]->format(), fprod,
                                                       Quant::round_half_even, Overflow::saturate);
  else
    for (std::size_t i = 0; i < 3; ++i)
      muls_[i] =
          std::make_unique<blocks::Multiplier>(*this, fmt::format("MUL{}", i + 1), va[i]->format(), vb[i]->format(),
                                               fprod, Quant::round_half_even, Overflow::saturate);
  sm = std::make_unique<blocks::MultiOperandAdder>(*this, "Sm", fprod, 3, fprod, Overflow::saturate);
  for (unsigned i = 0; i < 3; ++i) {
    blocks::Multiplier& m = mul(i);
    m.a(*va[i]);
    m.b(*vb[i]);
    m.clk(clk);
    sm->in(i)(m.p);
  }
}

} // namespace hwsim::figures
