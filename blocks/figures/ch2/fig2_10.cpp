// Fig. 2.10 netlist: per component SU (Fig. 2.11), Rg1 += D, Rg2 += Rg1.
#include "blocks/figures/ch2/fig2_10.hpp"

namespace hwsim::figures {

Fig2_10Lane::Fig2_10Lane(Module& parent, std::string name, const Signal& clk, const GpqLane& gpq,
                         const Signal& q_rounded, const Signal& dt, Format fd, Format out)
    : Module(parent, std::move(name)), zero(*this, "ZERO", Format::bit(), 0),
      su(*this, "SU", clk, gpq.g(), gpq.p(), dt, fd), rg1(*this, "Rg1", fd, fd, fd, Overflow::saturate),
      rg2(*this, "Rg2", fd, fd, q_rounded.format(), Overflow::saturate), trn(*this, "TRN", fd, 0, out) {
  // clang-format off
  rg1.clk(clk); rg1.d(su.d()); rg1.ld(su.w0()); rg1.clr(zero.y); rg1.sub(zero.y);
  rg2.clk(clk); rg2.d(rg1.q); rg2.ld(q_rounded); rg2.clr(zero.y); rg2.sub(zero.y);
  // clang-format on
  trn.x(rg2.q);
  // SU's Mx.sel, BK.open, RG.en and Rg1/Rg2's load and en come from the sequencer.
}

// CT is loaded with m − 2, as in Fig. 2.9a: the loop emits m − 1 pixels and
// the last instruction the m-th.
Fig2_10::Fig2_10(const Placement& at, std::string name, const Config& c)
    : QuadraticSpan(at, std::move(name), c, 2, c.frac + quad::kFdGuardBits),
      x(*this, "X", clk, gpq.x, qx.y, dt.data, quad::fd_format(formats().F), formats().unit()),
      y(*this, "Y", clk, gpq.y, qy.y, dt.data, quad::fd_format(formats().F), formats().unit()),
      z(*this, "Z", clk, gpq.z, qz.y, dt.data, quad::fd_format(formats().F), formats().unit()),
      seq(*this, "SEQ", c.program) {
  for (Fig2_10Lane* l : {&x, &y, &z}) {
    l->su.mx.sel(seq.control("SU.Mx.sel"));
    l->su.bk.open(seq.control("SU.BK.open"));
    l->su.rg.en(seq.control("SU.RG.en"));
    l->rg1.load(seq.control("Rg1.load"));
    l->rg1.en(seq.control("Rg1.en"));
    l->rg2.load(seq.control("Rg2.load"));
    l->rg2.en(seq.control("Rg2.en"));
  }
  wire_common(seq, {&x.trn.y, &y.trn.y, &z.trn.y});
}

} // namespace hwsim::figures
