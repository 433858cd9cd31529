// Fig. 2.11 netlist: the ring RG → Mx → Sm (+ BK) → MUL (×Δt) → RG and the
// wired ×2 of RG. The controls Mx.sel, BK.open, RG.en come from the parent's
// device's sequencer.
#include "blocks/figures/ch2/fig2_11.hpp"

namespace hwsim::figures {

Fig2_11Block::Fig2_11Block(Module& parent, std::string name, const Signal& clk, const Signal& g, const Signal& p,
                           const Signal& dt, Format fd)
    : Module(parent, std::move(name)), zero(*this, "ZERO", Format::bit(), 0),
      // G and P have fewer fraction bits and integer bits than fd: widening
      // adds wires only (exact).
      wg(*this, "WG", g.format(), 0, fd), wp(*this, "WP", p.format(), 0, fd), mx(*this, "Mx", fd, 2),
      bk(*this, "BK", fd),
      // |G|, |P| < 16 for any Fig. 2.8 inputs, Δt ≤ 1: |G·Δt + P| < 32 fits
      // s6.Y; saturation guards only words a corrupted control could make.
      sm(*this, "Sm", fd, Overflow::saturate),
      mul(*this, "MUL", fd, dt.format(), fd, Quant::round_half_even, Overflow::saturate), rg(*this, "RG", fd),
      // 2·G·Δt² < 32: the shifted word fits s6.Y, no wire is lost.
      shl(*this, "SHL", fd, 1, fd) {
  wg.x(g);
  wp.x(p);
  mx.in(0)(wg.y);
  mx.in(1)(rg.q);
  bk.d(wp.y);
  sm.a(mx.y);
  sm.b(bk.y);
  sm.adds(zero.y);
  mul.clk(clk);
  mul.a(sm.sum);
  mul.b(dt);
  rg.clk(clk);
  rg.d(mul.p);
  rg.clr(zero.y);
  shl.x(rg.q);
}

} // namespace hwsim::figures
