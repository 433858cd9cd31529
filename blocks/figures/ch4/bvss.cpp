// BVSS's netlist: stage 1 of the pipeline.
#include "blocks/figures/ch4/bvss.hpp"

#include "blocks/figures/ch4/words.hpp"

namespace hwsim::figures::subsystem {

Specular::Specular(Module& parent, std::string name, const Signal& clk, const Signal& s0, const Signal& ctx,
                   Signals3 w_ks, const Signal& gate, int frac)
    : Module(parent, std::move(name)), one(*this, "ONE", Format::bit(), 1), zero(*this, "ZERO", Format::bit(), 0),
      v1(*this, "V1", Format::bit()), adr1(*this, "ADR1", addr_f()), gs(*this, "GS", Format::u(frac + 1, frac)),
      sw(*this, "SW", Format::u(frac + 1, frac), 0, colour_f(frac)), rgs(*this, "RGS", colour_f(frac)),
      ads(*this, "ADS", addr_f()), v2(*this, "V2", Format::bit()) {
  // clang-format off
  v1.clk(clk); v1.d(s0); v1.en(one.y); v1.clr(zero.y);
  v2.clk(clk); v2.d(v1.q); v2.en(one.y); v2.clr(zero.y);
  adr1.clk(clk); adr1.d(ctx); adr1.en(s0); adr1.clr(zero.y);
  for (std::size_t i = 0; i < 3; ++i) {
    gs[i].d(*w_ks[i]); gs[i].open(gate);
    sw[i].x(gs[i].y);
    rgs[i].clk(clk); rgs[i].d(sw[i].y); rgs[i].en(v1.q); rgs[i].clr(zero.y);
  }
  ads.clk(clk); ads.d(adr1.q); ads.en(v1.q); ads.clr(zero.y);
  // clang-format on
}

} // namespace hwsim::figures::subsystem
