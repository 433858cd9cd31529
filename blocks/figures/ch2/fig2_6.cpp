// Fig. 2.6 netlist: the bisection step, and the figure around it.
#include "blocks/figures/ch2/fig2_6.hpp"

namespace hwsim::figures {

// ---- Bisector ----

Bisector::Bisector(Module& parent, std::string name, const Signal& clk, const Signal& en, Signals3 na, Signals3 nb,
                   const std::vector<double>& coeffs, bool wide, int frac)
    : Module(parent, std::move(name)), zero(*this, "ZERO", Format::bit(), 0),
      dot(*this, "DOTAB", clk, na, nb, Format::s(frac + 6, frac + 4)), x2(*this, "X2", dot.dot().format(), 1),
      poly(*this, "POLY", clk, x2.y, en, coeffs, wide, frac), rg3(*this, "Rg3", unit(frac)),
      rg2(*this, "Rg2", unit(frac)), sm2(*this, "Sm2", unit(frac), unit(frac), Format::s(frac + 3, frac)),
      mul3(*this, "MUL3", Format::s(frac + 3, frac), poly.y().format(), unit(frac), Quant::round_half_even,
           Overflow::saturate) {
  x2.x(dot.dot());
  for (std::size_t i = 0; i < 3; ++i) {
    for (auto* r : {&rg3[i], &rg2[i]}) {
      r->clk(clk);
      r->en(en);
      r->clr(zero.y);
    }
    rg3[i].d(*na[i]);
    rg2[i].d(*nb[i]);
    sm2[i].a(rg3[i].q);
    sm2[i].b(rg2[i].q);
    sm2[i].adds(zero.y);
    mul3[i].clk(clk);
    mul3[i].a(sm2[i].sum);
    mul3[i].b(poly.y());
  }
}

// ---- the figure ----

Fig2_6::Fig2_6(Simulator& sim, std::string name, const Config& c)
    : Device(sim, std::move(name)), nax(*this, "nax", Bisector::unit(c.frac)), nay(*this, "nay", nax.format()),
      naz(*this, "naz", nax.format()), nbx(*this, "nbx", nax.format()), nby(*this, "nby", nax.format()),
      nbz(*this, "nbz", nax.format()), seq(*this, "SEQ", c.program),
      norm(*this, "NORM", clk, seq.control("NORM.en"), {&nax, &nay, &naz}, {&nbx, &nby, &nbz}, c.coeffs, c.wide,
           c.frac) {
  for (Signal* s : {&nax, &nay, &naz, &nbx, &nby, &nbz}) s->set_external();
  seq.clk(clk);
  seq.start(start());
}

} // namespace hwsim::figures
