// BVcos's netlist, built in the order the blocks are labelled (the VCD's).
#include "blocks/figures/ch4/bvcos.hpp"

#include "blocks/figures/ch4/words.hpp"

namespace hwsim::figures::subsystem {

CosGamma::CosGamma(Module& parent, std::string name, const Nets& in, Method method, Brdf brdf, int frac,
                   const Fig3_2::Config& angle, const Fig3_5::Config& recurrence, Format ndotl)
    : Module(parent, std::move(name)) {
  const bool angular = method == Method::angular, phong = brdf == Brdf::phong;
  const bool two_pass = angular || multi_cycle(brdf);
  const Signal& clk = *in.clk;
  const Signal* cosg = nullptr; // cos γ of the stream (not Fig. 3.2's)
  if (angular) {
    if (phong) f35 = std::make_unique<Fig3_5>(*this, "fig3_5", clk, *in.np_start, recurrence); // in step with BVDS's
    else f32 = std::make_unique<Fig3_2>(*this, "fig3_2", clk, angle);
  } else if (!phong) {
    dot = std::make_unique<Fig2_4>(*this, "DOTNH", clk, in.n, in.h, unit_f(frac), Fig2_4::Labels::vector);
    cosg = &dot->dot();
  } else {
    dotv = std::make_unique<Fig2_4>(*this, "DOTV", clk, in.n, in.v, unit_f(frac), Fig2_4::Labels::vector);
    dotlv = std::make_unique<Fig2_4>(*this, "DOTLV", clk, in.l, in.v, unit_f(frac), Fig2_4::Labels::vector);
  }
  if (phong) {
    const Signal& ndotv = angular ? f35->fb.d.signal() : dotv->dot();
    const Signal& ldotv = angular ? *in.lv : dotlv->dot();
    x2 = std::make_unique<blocks::WiredShift>(*this, "X2", ndotl, 1);
    mul = std::make_unique<blocks::Multiplier>(*this, "MUL", x2->y.format(), ndotv.format(), unit_f(frac),
                                               Quant::round_half_even, Overflow::saturate);
    // clang-format off
    mul->a(x2->y); mul->b(ndotv); mul->clk(clk);
    sm = std::make_unique<blocks::Adder>(*this, "Sm", unit_f(frac), Overflow::saturate);
    sm->a(mul->p); sm->b(ldotv); sm->sub(*in.one); sm->cin(*in.one);
    cosg = &sm->sum;
  }
  // CGB (two passes): written in pass 1 — by Fig. 3.2 in its own order, or
  // at CTX by the stream — and read at CTX in pass 2.
  if (two_pass) {
    cgb = std::make_unique<blocks::LineBuffer>(*this, "CGB", unit_f(frac), 8);
    cgb->clk(clk); cgb->raddr(*in.ctx);
    if (f32) {
      adw = std::make_unique<blocks::WiredShift>(*this, "ADW", f32->fbx.d.format(), 0, addr_f());
      adw->x(f32->fbx.d.signal());
      cgb->waddr(adw->y); cgb->wdata(f32->fbd.d.signal()); cgb->we(f32->fbx.valid.signal());
    } else {
      gw = std::make_unique<blocks::KeyBlock>(*this, "GW", Format::bit());
      gw->open(*in.hl);
      cgb->waddr(*in.ctx); cgb->wdata(*cosg); cgb->we(gw->y);
    }
  }
  if (f32) {
    gc = std::make_unique<blocks::KeyBlock>(*this, "GC", Format::bit());
    gc->d(*in.cos_start); gc->open(*in.hl);
    f32->start_on(gc->y);
    // Without a highlight Fig. 3.2 is not started and counts as done (its
    // done flag is low until its first run).
    mcd = std::make_unique<blocks::Multiplexer>(*this, "MCD", Format::bit(), 2);
    mcd->in(0)(*in.one); mcd->in(1)(f32->seq.done); mcd->sel(*in.hl);
  }
  // The output stage: max(0, cos γ), as Phong's formula reads. cos^n needs
  // it (an even n would turn a negative cos γ positive); the clamped models
  // give 0 there anyway.
  const Signal& c = two_pass ? cgb->rdata : *cosg;
  cz = std::make_unique<blocks::Constant>(*this, "CZ", c.format(), 0);
  cmpc = std::make_unique<blocks::Comparator>(*this, "CMPC", c.format());
  clc = std::make_unique<blocks::Multiplexer>(*this, "CLC", c.format(), 2);
  cmpc->a(c); cmpc->b(cz->y);
  clc->in(0)(c); clc->in(1)(cz->y); clc->sel(cmpc->lt);
  // clang-format on
}

void CosGamma::diffuse(const Signal& ndotl) { x2->x(ndotl); }

void CosGamma::strobe(const Signal& vs) { gw->d(vs); }

} // namespace hwsim::figures::subsystem
