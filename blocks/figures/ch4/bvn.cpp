// BVN's netlist: LA steps L, NORML and NORMH are the baseline's normaliser
// (seed 6 bits, two Newton–Raphson steps).
#include "blocks/figures/ch4/bvn.hpp"

#include "blocks/figures/ch4/words.hpp"

namespace hwsim::figures::subsystem {

VectorH::VectorH(Module& parent, std::string name, const Signal& clk, Signals3 la_in, Signals3 dl, const Signal& load,
                 Signals3 v, int frac)
    : Module(parent, std::move(name)), zero(*this, "ZERO", Format::bit(), 0),
      la(*this, "LA", step_f(frac), Overflow::saturate),
      lt(*this, "LT", step_f(frac), 0, Format::s(frac + 7, frac + 4)),
      norml(*this, "NORML", clk, {&lt.x.y, &lt.y.y, &lt.z.y}, frac, 6, 2),
      smh(*this, "SmH", unit_f(frac), unit_f(frac), Format::s(frac + 3, frac), Overflow::saturate),
      normh(*this, "NORMH", clk, {&smh.x.sum, &smh.y.sum, &smh.z.sum}, frac, 6, 2) {
  for (std::size_t i = 0; i < 3; ++i) {
    lt[i].x(la[i].q);
    // clang-format off
    smh[i].a(norml.n(i)); smh[i].b(*v[i]); smh[i].adds(zero.y);
    la[i].clk(clk); la[i].d(*dl[i]); la[i].ld(*la_in[i]); la[i].load(load); la[i].clr(zero.y); la[i].sub(zero.y);
    // clang-format on
  }
}

void VectorH::step_on(const Signal& vs) {
  for (std::size_t i = 0; i < 3; ++i) la[i].en(vs);
}

} // namespace hwsim::figures::subsystem
