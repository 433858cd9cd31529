// BVIK's netlist: stage 2 of the pipeline and the frame-buffer port.
#include "blocks/figures/ch4/bvik.hpp"

#include "blocks/figures/ch4/words.hpp"

namespace hwsim::figures::subsystem {

ColourIntensity::ColourIntensity(Module& parent, std::string name, const Nets& in, int frac)
    : Module(parent, std::move(name)), zero(*this, "ZERO", Format::bit(), 0), one(*this, "ONE", Format::bit(), 1),
      mfs(*this, "MFS", Format::bit(), 2), rgd1(*this, "RGD1", colour_f(frac)), rgd2(*this, "RGD2", colour_f(frac)),
      acc(*this, "ACC", colour_f(frac), 8), mb(*this, "MB", colour_f(frac), 2),
      sm(*this, "Sm", colour_f(frac), 3u, colour_f(frac), Overflow::saturate),
      k255(*this, "K255", Format::u(8, 0), 255),
      q8(*this, "Q8", colour_f(frac), Format::u(8, 0), Format::u(8, 0), Quant::round_half_up, Overflow::saturate),
      ge1(*this, "GE1", Format::bit()), ge2(*this, "GE2", Format::bit()), fba(*this, "FBA", addr_f()),
      fb(*this, "FB", Format::u(8, 0)) {
  const Signal& clk = *in.clk;
  // clang-format off
  mfs.in(0)(*in.first); mfs.in(1)(zero.y); mfs.sel(*in.p2);
  ge2.d(ge1.y);
  for (std::size_t i = 0; i < 3; ++i) {
    rgd1[i].clk(clk); rgd1[i].d(*in.diffuse[i]); rgd1[i].en(*in.s0); rgd1[i].clr(*in.p2);
    rgd2[i].clk(clk); rgd2[i].d(rgd1[i].q); rgd2[i].en(*in.v1); rgd2[i].clr(zero.y);
    acc[i].clk(clk); acc[i].waddr(*in.address); acc[i].raddr(*in.address); acc[i].we(*in.v2);
    acc[i].wdata(sm[i].sum);
    mb[i].in(0)(acc[i].rdata); mb[i].in(1)(*in.ambient[i]); mb[i].sel(mfs.y);
    sm[i].in(0)(mb[i].y); sm[i].in(1)(rgd2[i].q); sm[i].in(2)(*in.specular[i]);
    q8[i].clk(clk); q8[i].a(sm[i].sum); q8[i].b(k255.y);
    fb[i].clk(clk); fb[i].d(q8[i].p); fb[i].valid(ge2.y);
  }
  ge1.d(*in.v2); ge1.open(*in.emit);
  ge2.open(*in.last);
  fba.clk(clk); fba.d(*in.address); fba.valid(ge2.y);
  // clang-format on
}

} // namespace hwsim::figures::subsystem
