// Fig. 2.6's bench.
#include "blocks/benches/ch2/fig2_6.hpp"

#include "blocks/benches/ch2/norm_common.hpp"

#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace hwsim::schematics {

std::vector<Pin> Fig2_6Bench::pins() const {
  const std::string dom = fmt::format("unit vectors at most {}° apart", max_angle());
  return {
      input("na", {&dev.nax, &dev.nay, &dev.naz}, "unit normal N_a (x,y,z)", -1, 1, dom, {0.6, 0.8, 0.0}),
      input("nb", {&dev.nbx, &dev.nby, &dev.nbz}, "unit normal N_b (x,y,z)", -1, 1, dom, {0.48, 0.64, 0.6}),
      output("n", {&dev.norm.n(0), &dev.norm.n(1), &dev.norm.n(2)}, "(N_a + N_b)/sqrt(2 + z) (NORM.MUL3)"),
  };
}

std::pair<std::string, std::vector<std::string>> Fig2_6Bench::sweep_variants() const {
  return {"coeffs", {"thesis-1", "thesis-2", "minimax-rel-1", "minimax-rel-2"}};
}

Values Fig2_6Bench::reference(const Values& in) const {
  // The exact bisector (N_a + N_b)/|N_a + N_b| — the unit normal at the
  // pair's middle, which the device approximates.
  const normc::Vec s = normc::normalize(
      {in.at("na")[0] + in.at("nb")[0], in.at("na")[1] + in.at("nb")[1], in.at("na")[2] + in.at("nb")[2]});
  return {{"n", {s[0], s[1], s[2]}}};
}

std::vector<std::string> Fig2_6Bench::domain_warnings(const Values& in) const {
  auto w = Bench::domain_warnings(in);
  for (auto& s : normc::unit_warnings(in, {"na", "nb"})) w.push_back(s);
  for (auto& s : normc::angle_warnings(in, max_angle(),
                                       cfg_.wide ? "z = 2 cos ψ < 0 is below the lowest fitted piece"
                                                 : "z = 2 cos ψ < √2 is outside the polynomial's interval [√2, 2]; "
                                                   "N keeps its direction but not its length (domain=wide extends it)"))
    w.push_back(s);
  return w;
}

std::vector<Values> Fig2_6Bench::sweep_inputs(std::size_t samples, std::uint64_t seed,
                                              const std::map<std::string, Range>&) const {
  return normc::pair_sweep_inputs(samples, seed, max_angle());
}

std::vector<Table> Fig2_6Bench::sweep_analysis(std::size_t samples) {
  // The error by pair angle, past the domain too: what the first halving of
  // a span wider than 45° costs with the thesis's polynomial.
  Table t;
  t.title = fmt::format("{} by pair angle (domain ends at {}°), {} pairs per row", set().name, max_angle(),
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
    const auto& pieces = dev.norm.poly.piece_list();
    double py = approx::eval_poly(pieces.front().a, z);
    for (const auto& pc : pieces)
      if (z >= pc.lo) py = approx::eval_poly(pc.a, z);
    t.rows.push_back({fmt::format("{:.0f}°", ang), fmt::format("{:.4f}", z),
                      fmt::format("{:+.4f} %", (py / approx::inv_sqrt_2pz(z) - 1) * 100), fmt::format("{:.3e}", le),
                      fmt::format("{:.5f}°", ae), ang <= max_angle() ? "yes" : "no"});
  }
  return {t};
}

} // namespace hwsim::schematics
