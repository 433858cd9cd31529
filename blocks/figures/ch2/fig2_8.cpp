// Fig. 2.8 netlist: five exact adders per component; the ×2 and ×4 are wires.
#include "blocks/figures/ch2/fig2_8.hpp"

#include "blocks/figures/formats.hpp"
#include "blocks/figures/ch2/h_block.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace hwsim::schematics {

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
      w4c(*this, "W4c", nc.format(), 2, sum_format(common_frac(nl, np, nc))),
      sm1(*this, "Sm1", wl.y.format()), w2s(*this, "W2s", wl.y.format(), 1, wl.y.format()),
      sm2(*this, "Sm2", wl.y.format()), sm3(*this, "Sm3", wl.y.format()), sm4(*this, "Sm4", wl.y.format()),
      sm5(*this, "Sm5", wl.y.format()) {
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

const Info& Fig2_8::static_info() {
  static const Info i{"fig2_8", "Fig. 2.8", "G, P, Q of quadratic interpolation from N_l, N_p, N_c (adders only)"};
  return i;
}

Fig2_8::Fig2_8(Simulator& sim, const Params& p)
    : Schematic(sim, "fig2_8"), frac_(quad::frac_bits(p)), nax(*this, "nax", formats::unit(frac_)),
      nay(*this, "nay", nax.format()), naz(*this, "naz", nax.format()), nbx(*this, "nbx", nax.format()),
      nby(*this, "nby", nax.format()), nbz(*this, "nbz", nax.format()), ncx(*this, "ncx", nax.format()),
      ncy(*this, "ncy", nax.format()), ncz(*this, "ncz", nax.format()),
      gpq(*this, "GPQ", {&nax, &nay, &naz}, {&nbx, &nby, &nbz}, {&ncx, &ncy, &ncz}) {
  check_params(p, {"frac_bits"}, "fig2_8");
  for (Signal* s : {&nax, &nay, &naz, &nbx, &nby, &nbz, &ncx, &ncy, &ncz}) s->set_external();
}

std::vector<PortSpec> Fig2_8::ports() const {
  const Format u = nax.format(), w = gpq.x.g().format();
  const double r = 1 / std::sqrt(2.0);
  return {
      {"na", true, Shape::vector3, u, "left end normal N_l (x,y,z)", -1, 1, "unit vector", {1, 0, 0}},
      {"nb", true, Shape::vector3, u, "right end normal N_p (x,y,z)", -1, 1, "unit vector", {0, 1, 0}},
      {"nc", true, Shape::vector3, u, "centre normal N_c (x,y,z)", -1, 1, "unit vector", {r, r, 0}},
      {"g", false, Shape::vector3, w, "G = 2N_l + 2N_p − 4N_c (GPQ.*.Sm2)", 0, 0, "", {}},
      {"p", false, Shape::vector3, w, "P = 4N_c − N_p − 3N_l (GPQ.*.Sm5)", 0, 0, "", {}},
      {"q", false, Shape::vector3, w, "Q = N_l (GPQ.*.Wl)", 0, 0, "", {}},
  };
}

std::map<std::string, std::string> Fig2_8::parameters() const { return {{"frac_bits", std::to_string(frac_)}}; }

void Fig2_8::load(const Values& in) {
  const auto& a = get(in, "na", 3);
  const auto& b = get(in, "nb", 3);
  const auto& c = get(in, "nc", 3);
  put(nax, "na", a[0]); put(nay, "na", a[1]); put(naz, "na", a[2]);
  put(nbx, "nb", b[0]); put(nby, "nb", b[1]); put(nbz, "nb", b[2]);
  put(ncx, "nc", c[0]); put(ncy, "nc", c[1]); put(ncz, "nc", c[2]);
}

Values Fig2_8::outputs() const {
  Values v;
  for (int i = 0; i < 3; ++i) {
    v["g"].push_back(gpq.lane(i).g().to_double());
    v["p"].push_back(gpq.lane(i).p().to_double());
    v["q"].push_back(gpq.lane(i).q().to_double());
  }
  return v;
}

Values Fig2_8::reference(const Values& in) const {
  const auto& a = in.at("na");
  const auto& b = in.at("nb");
  const auto& c = in.at("nc");
  Values v;
  for (std::size_t i = 0; i < 3; ++i) {
    v["g"].push_back(2 * a[i] + 2 * b[i] - 4 * c[i]);
    v["p"].push_back(4 * c[i] - b[i] - 3 * a[i]);
    v["q"].push_back(a[i]);
  }
  return v;
}

std::unique_ptr<Schematic> make_fig2_8(Simulator& sim, const Params& p) { return std::make_unique<Fig2_8>(sim, p); }

} // namespace hwsim::schematics
