// The bench of Figs. 3.6, 3.7 and Lyon's models.
#include "blocks/benches/ch3/fig3_6.hpp"

#include <algorithm>
#include <cmath>

namespace hwsim::schematics {

const Info& Fig3_6Bench::static_info(Variant v) {
  static const Info i36{"fig3_6", "Fig. 3.6",
                        "cosine-quadratic specular W = ((n/2)(cos γ − 1) + 1)², clamped; R, G, B"};
  static const Info i37{"fig3_7", "Fig. 3.7", "specular W = ((7n/16)(cos γ − 1) + 1)², 7n/16 = n/2 − n/16 wired"};
  static const Info il4{"lyon4", "Lyon k=4", "Lyon's specular W = max(0, 1 − (n/4)(1 − cos γ))⁴"};
  static const Info il8{"lyon8", "Lyon k=8", "Lyon's specular W = max(0, 1 − (n/8)(1 − cos γ))⁸"};
  switch (v) {
  case figures::Fig3_6::Variant::fig3_6: return i36;
  case figures::Fig3_6::Variant::fig3_7: return i37;
  case figures::Fig3_6::Variant::lyon4: return il4;
  case figures::Fig3_6::Variant::lyon8: return il8;
  }
  return i36;
}

figures::Fig3_6::Config Fig3_6Bench::config(ParamReader& r, Variant v) {
  figures::Fig3_6::Config c;
  c.variant = v;
  c.frac = frac_param(r);
  c.n_bits = n_bits_param(r);
  const bool lyon = v == Variant::lyon4 || v == Variant::lyon8;
  c.prom_clamp = r.choice("clamp", lyon ? std::vector<std::string>{"sign", "prom"}
                                        : std::vector<std::string>{"prom", "sign"}) == "prom";
  c.program = load_program(r);
  return c;
}

Fig3_6Bench::Fig3_6Bench(Simulator& sim, ParamReader r, Variant v)
    : SpecularBench(r), cfg_(config(r, v)), clamp_(cfg_.prom_clamp ? "prom" : "sign"),
      dev(sim, static_info(v).id, cfg_) {
  attach(dev, r);
}

double Fig3_6Bench::model(Variant v, double c, double nv) {
  const auto lobe = figures::Fig3_6::lobe_of(v);
  const double t = 1 - nv * lobe.num / lobe.den * (1 - c);
  return t < 0 ? 0.0 : std::pow(t, lobe.k);
}

double Fig3_6Bench::model(double c, double nv) const { return model(cfg_.variant, c, nv); }

double Fig3_6Bench::clamp_cos(double nv) const {
  if (nv <= 0) return -1;
  const auto lobe = figures::Fig3_6::lobe_of(cfg_.variant);
  return std::max(-1.0, 1 - static_cast<double>(lobe.den) / (lobe.num * nv));
}

std::string Fig3_6Bench::w_meaning() const {
  return clamp_ == "prom"
             ? "W, the distribution function (BK: the last square, or 0 where CMP says cos γ is below the PROM's boundary)"
             : "W, the distribution function (BK: the last square, or 0 where Sm2's sign says t < 0)";
}

} // namespace hwsim::schematics
