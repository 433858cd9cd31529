// BVDS's netlist.
#include "blocks/figures/ch4/bvds.hpp"

#include "blocks/figures/ch4/words.hpp"

namespace hwsim::figures::subsystem {

Diffuse::Diffuse(Module& parent, std::string name, const Signal& clk, bool angular, Signals3 n, Signals3 l,
                 const Signal& np_start, const Fig3_5::Config& recurrence, Signals3 kd, int frac)
    : Module(parent, std::move(name)) {
  if (angular) f35 = std::make_unique<Fig3_5>(*this, "fig3_5", clk, np_start, recurrence);
  else dot = std::make_unique<Fig2_4>(*this, "DOTNL", clk, n, l, unit_f(frac), Fig2_4::Labels::vector);
  const Signal& nl = ndotl();
  const Format f = nl.format();
  z = std::make_unique<blocks::Constant>(*this, "Z", f, 0);
  cmp = std::make_unique<blocks::Comparator>(*this, "CMP", f);
  cl = std::make_unique<blocks::Multiplexer>(*this, "CL", f, 2);
  mul = std::make_unique<Trio<blocks::Multiplier>>(*this, "MUL", f, kd_f(frac), colour_f(frac), Quant::round_half_even,
                                                   Overflow::saturate);
  // clang-format off
  cmp->a(nl); cmp->b(z->y);
  cl->in(0)(nl); cl->in(1)(z->y); cl->sel(cmp->lt);
  // clang-format on
  for (std::size_t i = 0; i < 3; ++i) {
    (*mul)[i].a(cl->y);
    (*mul)[i].b(*kd[i]);
    (*mul)[i].clk(clk);
  }
}

} // namespace hwsim::figures::subsystem
