// Fig. 2.6 netlist: the bisection device, and the schematic around it.
#include "blocks/figures/ch2/fig2_6.hpp"

#include "blocks/figures/ch2/norm_common.hpp"

#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace hwsim::schematics {

// ---- Bisector ----

Bisector::Bisector(Module& parent, std::string name, const Signal& clk, const Signal& en, Signals3 na, Signals3 nb,
                   const std::vector<double>& coeffs, bool wide, int frac)
    : Module(parent, std::move(name)), zero(*this, "ZERO", Format::bit(), 0),
      dot(*this, "DOT", clk, na, nb, Format::s(frac + 6, frac + 4)), x2(*this, "X2", dot.dot().format(), 1),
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
    sm2[i].cin(zero.y);
    sm2[i].sub(zero.y);
    mul3[i].clk(clk);
    mul3[i].a(sm2[i].sum);
    mul3[i].b(poly.y());
  }
}

// ---- the schematic ----

const Info& Fig2_6::static_info() {
  static const Info i{"fig2_6", "Fig. 2.6", "bisection step N = (N_a + N_b)/sqrt(2+z), z = 2 N_a·N_b"};
  return i;
}

std::vector<microcode::ControlField> Fig2_6::control_fields() {
  return {{"NORM.en", 1, "load Rg3 ← N_a, Rg2 ← N_b, Rg1 ← z"}};
}

Fig2_6::Fig2_6(Simulator& sim, const Params& p)
    : Schematic(sim, "fig2_6"), set_(normc::inv_sqrt_set(p)), frac_(normc::frac_bits(p)),
      wide_(normc::choice_param(p, "domain", {"thesis", "wide"}) == "wide"),
      nax(*this, "nax", Bisector::unit(frac_)), nay(*this, "nay", nax.format()), naz(*this, "naz", nax.format()),
      nbx(*this, "nbx", nax.format()), nby(*this, "nby", nax.format()), nbz(*this, "nbz", nax.format()),
      seq(*this, "SEQ", normc::program_of(p, "fig2_6", control_fields(), {})),
      norm(*this, "NORM", clk, seq.control("NORM.en"), {&nax, &nay, &naz}, {&nbx, &nby, &nbz}, set_.a, wide_,
           frac_) {
  check_params(p, {"coeffs", "frac_bits", "domain"}, "fig2_6");
  for (Signal* s : {&nax, &nay, &naz, &nbx, &nby, &nbz}) s->set_external();
  seq.clk(clk);
  seq.start(start);
}

std::vector<PortSpec> Fig2_6::ports() const {
  const Format f = nax.format();
  const std::string dom = fmt::format("unit vectors at most {}° apart", max_angle());
  return {
      {"na", true, Shape::vector3, f, "unit normal N_a (x,y,z)", -1, 1, dom, {0.6, 0.8, 0.0}},
      {"nb", true, Shape::vector3, f, "unit normal N_b (x,y,z)", -1, 1, dom, {0.48, 0.64, 0.6}},
      {"n", false, Shape::vector3, f, "(N_a + N_b)/sqrt(2 + z) (NORM.MUL3)", 0, 0, "", {}},
  };
}

std::map<std::string, std::string> Fig2_6::parameters() const {
  return {{"coeffs", set_.name}, {"frac_bits", std::to_string(frac_)}, {"domain", wide_ ? "wide" : "thesis"}};
}

std::pair<std::string, std::vector<std::string>> Fig2_6::sweep_variants() const {
  return {"coeffs", {"thesis-1", "thesis-2", "minimax-rel-1", "minimax-rel-2"}};
}

void Fig2_6::load(const Values& in) {
  const auto& a = get(in, "na", 3);
  const auto& b = get(in, "nb", 3);
  put(nax, "na", a[0]); put(nay, "na", a[1]); put(naz, "na", a[2]);
  put(nbx, "nb", b[0]); put(nby, "nb", b[1]); put(nbz, "nb", b[2]);
}

Values Fig2_6::outputs() const {
  return {{"n", {norm.n(0).to_double(), norm.n(1).to_double(), norm.n(2).to_double()}}};
}

Values Fig2_6::reference(const Values& in) const {
  // The exact bisector (N_a + N_b)/|N_a + N_b| — the unit normal at the
  // pair's middle, which the device approximates.
  const normc::Vec s = normc::normalize({in.at("na")[0] + in.at("nb")[0], in.at("na")[1] + in.at("nb")[1],
                                         in.at("na")[2] + in.at("nb")[2]});
  return {{"n", {s[0], s[1], s[2]}}};
}

std::vector<std::string> Fig2_6::domain_warnings(const Values& in) const {
  auto w = Schematic::domain_warnings(in);
  for (auto& s : normc::unit_warnings(in, {"na", "nb"})) w.push_back(s);
  for (auto& s : normc::angle_warnings(in, max_angle(),
                                       wide_ ? "z = 2 cos ψ < 0 is below the lowest fitted piece"
                                             : "z = 2 cos ψ < √2 is outside the polynomial's interval [√2, 2]; "
                                               "N keeps its direction but not its length (domain=wide extends it)"))
    w.push_back(s);
  return w;
}

std::vector<Values> Fig2_6::sweep_inputs(std::size_t samples, std::uint64_t seed,
                                         const std::map<std::string, Range>&) const {
  return normc::pair_sweep_inputs(samples, seed, max_angle());
}

std::vector<Table> Fig2_6::sweep_analysis(std::size_t samples) {
  // The error by pair angle, past the domain too: what the first halving of
  // a span wider than 45° costs with the thesis's polynomial.
  Table t;
  t.title = fmt::format("{} by pair angle (domain ends at {}°), {} pairs per row", set_.name, max_angle(),
                        std::max<std::size_t>(samples / 20, 10));
  t.columns = {"angle", "z = 2cos ψ", "poly rel err", "max | |N| − 1 |", "max angle err", "in domain"};
  Rng rng(7);
  const std::size_t per = std::max<std::size_t>(samples / 20, 10);
  for (double ang : {0.0, 15.0, 30.0, 45.0, 50.0, 60.0, 70.0, 80.0, 90.0}) {
    double le = 0, ae = 0;
    for (std::size_t k = 0; k < per; ++k) {
      const normc::Vec a = normc::random_unit(rng), b = normc::at_angle(a, ang, rng);
      const Values in{{"na", {a[0], a[1], a[2]}}, {"nb", {b[0], b[1], b[2]}}};
      run(in);
      const auto h = outputs().at("n");
      const auto r = reference(in).at("n");
      const normc::Vec hv{h[0], h[1], h[2]}, rv{r[0], r[1], r[2]};
      le = std::max(le, std::fabs(normc::norm(hv) - 1));
      ae = std::max(ae, normc::angle_deg(hv, rv));
    }
    const double z = 2 * std::cos(ang * std::numbers::pi / 180);
    // The piece the device uses at z (the lowest one below its range).
    double py = approx::eval_poly(norm.poly.piece_list().front().a, z);
    for (const auto& pc : norm.poly.piece_list())
      if (z >= pc.lo) py = approx::eval_poly(pc.a, z);
    t.rows.push_back({fmt::format("{:.0f}°", ang), fmt::format("{:.4f}", z),
                      fmt::format("{:+.4f} %", (py / approx::inv_sqrt_2pz(z) - 1) * 100), fmt::format("{:.3e}", le),
                      fmt::format("{:.5f}°", ae), ang <= max_angle() ? "yes" : "no"});
  }
  return {t};
}

std::unique_ptr<Schematic> make_fig2_6(Simulator& sim, const Params& p) { return std::make_unique<Fig2_6>(sim, p); }

} // namespace hwsim::schematics
