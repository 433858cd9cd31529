// Fig. 2.8 netlist: five exact adders per component; the ×2 and ×4 are wires.
#include "blocks/figures/ch2/fig2_8.hpp"

#include "blocks/figures/formats.hpp"

#include <algorithm>

namespace hwsim::figures {

namespace {
int common_frac(const Signal& a, const Signal& b, const Signal& c) {
  return std::max({a.format().frac, b.format().frac, c.format().frac});
}
} // namespace

GpqLane::GpqLane(Module& parent, std::string name, const Signal& nl, const Signal& np, const Signal& nc)
    : Module(parent, std::move(name)), zero(*this, "ZERO", Format::bit(), 0), one(*this, "ONE", Format::bit(), 1),
      // Widening onto s5.X and shifting left by 1 or 2 only adds wires: the
      // values (|x| < 2 in, < 8 after ×4) fit, so no bit is lost.
      wl(*this, "Wl", nl.format(), 0, sum_format(common_frac(nl, np, nc))),
      w2l(*this, "W2l", nl.format(), 1, sum_format(common_frac(nl, np, nc))),
      wp(*this, "Wp", np.format(), 0, sum_format(common_frac(nl, np, nc))),
      w4c(*this, "W4c", nc.format(), 2, sum_format(common_frac(nl, np, nc))), sm1(*this, "Sm1", wl.y.format()),
      w2s(*this, "W2s", wl.y.format(), 1, wl.y.format()), sm2(*this, "Sm2", wl.y.format()),
      sm3(*this, "Sm3", wl.y.format()), sm4(*this, "Sm4", wl.y.format()), sm5(*this, "Sm5", wl.y.format()) {
  wl.x(nl);
  w2l.x(nl);
  wp.x(np);
  w4c.x(nc);
  auto add = [&](blocks::Adder& s, const Signal& a, const Signal& b, bool subtract) {
    s.a(a);
    s.b(b);
    s.sub(subtract ? one.y : zero.y);
    s.cin(subtract ? one.y : zero.y); // a − b = a + ~b + 1
  };
  add(sm1, wl.y, wp.y, false);
  w2s.x(sm1.sum);
  add(sm2, w2s.y, w4c.y, true);
  add(sm3, wl.y, w2l.y, false);
  add(sm4, wp.y, sm3.sum, false);
  add(sm5, w4c.y, sm4.sum, true);
}

Fig2_8::Fig2_8(Simulator& sim, std::string name, int frac)
    : Device(sim, std::move(name)), nax(*this, "nax", formats::unit(frac)), nay(*this, "nay", nax.format()),
      naz(*this, "naz", nax.format()), nbx(*this, "nbx", nax.format()), nby(*this, "nby", nax.format()),
      nbz(*this, "nbz", nax.format()), ncx(*this, "ncx", nax.format()), ncy(*this, "ncy", nax.format()),
      ncz(*this, "ncz", nax.format()), gpq(*this, "GPQ", {&nax, &nay, &naz}, {&nbx, &nby, &nbz}, {&ncx, &ncy, &ncz}) {
  for (Signal* s : {&nax, &nay, &naz, &nbx, &nby, &nbz, &ncx, &ncy, &ncz}) s->set_external();
}

} // namespace hwsim::figures
