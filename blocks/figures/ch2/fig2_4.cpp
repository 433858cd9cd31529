// Fig. 2.4 netlist. Products are rounded half-even to the unit format; the
// sum saturates (it can pass ±1 by rounding or for non-unit inputs).
#include "blocks/figures/ch2/fig2_4.hpp"

#include "blocks/figures/formats.hpp"

#include <fmt/format.h>

namespace hwsim::schematics {

namespace {
int frac_param(const Params& p, int dflt) {
  auto it = p.values.find("frac_bits");
  if (it == p.values.end()) return dflt;
  try {
    std::size_t used = 0;
    int f = std::stoi(it->second, &used);
    if (used != it->second.size() || f < 4 || f > 30) throw std::invalid_argument("");
    return f;
  } catch (...) {
    throw InputError(fmt::format("frac_bits must be a whole number from 4 to 30, not '{}'", it->second));
  }
}
} // namespace

const Info& Fig2_4::static_info() {
  static const Info i{"fig2_4", "Fig. 2.4", "dot product of two unit vectors (cos ψ)"};
  return i;
}

Fig2_4::Fig2_4(Simulator& sim, const Params& p)
    : Schematic(sim, "fig2_4"),
      ax(*this, "ax", formats::unit(frac_param(p, 16))), ay(*this, "ay", ax.format()), az(*this, "az", ax.format()),
      bx(*this, "bx", ax.format()), by(*this, "by", ax.format()), bz(*this, "bz", ax.format()),
      mul1(*this, "MUL1", ax.format(), ax.format(), ax.format()),
      mul2(*this, "MUL2", ax.format(), ax.format(), ax.format()),
      mul3(*this, "MUL3", ax.format(), ax.format(), ax.format()),
      sm(*this, "Sm", ax.format(), 3, ax.format(), Overflow::saturate), frac_(ax.format().frac) {
  check_params(p, {"frac_bits"}, "fig2_4");
  for (Signal* s : {&ax, &ay, &az, &bx, &by, &bz}) s->set_external();
  mul1.a(ax); mul1.b(bx); mul1.clk(clk);
  mul2.a(ay); mul2.b(by); mul2.clk(clk);
  mul3.a(az); mul3.b(bz); mul3.clk(clk);
  sm.in(0)(mul1.p); sm.in(1)(mul2.p); sm.in(2)(mul3.p);
}

std::vector<PortSpec> Fig2_4::ports() const {
  const Format f = ax.format();
  return {
      {"a", true, Shape::vector3, f, "unit vector N_a (x,y,z)", -1, 1, "components in [−1, 1]", {0.6, 0.8, 0.0}},
      {"b", true, Shape::vector3, f, "unit vector N_b (x,y,z)", -1, 1, "components in [−1, 1]", {0.0, 0.6, 0.8}},
      {"dot", false, Shape::scalar, sm.sum.format(), "a·b = cos ψ (Sm.sum)", 0, 0, "", {}},
  };
}

std::map<std::string, std::string> Fig2_4::parameters() const { return {{"frac_bits", std::to_string(frac_)}}; }

void Fig2_4::load(const Values& in) {
  const auto& a = get(in, "a", 3);
  const auto& b = get(in, "b", 3);
  put(ax, "a", a[0]); put(ay, "a", a[1]); put(az, "a", a[2]);
  put(bx, "b", b[0]); put(by, "b", b[1]); put(bz, "b", b[2]);
}

Values Fig2_4::outputs() const { return {{"dot", {sm.sum.to_double()}}}; }

Values Fig2_4::reference(const Values& in) const {
  const auto& a = in.at("a");
  const auto& b = in.at("b");
  return {{"dot", {a[0] * b[0] + a[1] * b[1] + a[2] * b[2]}}};
}

std::unique_ptr<Schematic> make_fig2_4(Simulator& sim, const Params& p) { return std::make_unique<Fig2_4>(sim, p); }

} // namespace hwsim::schematics
