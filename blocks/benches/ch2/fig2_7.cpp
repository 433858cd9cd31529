// Fig. 2.7's bench.
#include "blocks/benches/ch2/fig2_7.hpp"

#include "blocks/benches/ch2/fig2_5.hpp"
#include "blocks/benches/ch2/norm_common.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace hwsim::schematics {

figures::Fig2_7::Config Fig2_7Bench::config(ParamReader& r) {
  figures::Fig2_7::Config c;
  c.coeffs = inv_sqrt_set(r).a;
  c.frac = r.whole("frac_bits", 16, 4, 30);
  c.d = r.real("d", 0.02, 1e-4, 0.5);
  c.wide = r.choice("domain", {"wide", "thesis"}) == "wide";
  c.program = r.program("fig2_7");
  return c;
}

Fig2_7Bench::Fig2_7Bench(Simulator& sim, ParamReader r)
    : set_(&inv_sqrt_set(r)), cfg_(config(r)), dev(sim, "fig2_7", cfg_) {
  attach(dev, r);
}

std::string Fig2_7Bench::ends_domain() const {
  return cfg_.wide ? "unit vectors at most 90° apart"
                   : "unit vectors at most 90° apart (45° for the thesis's polynomial)";
}

Values Fig2_7Bench::reference(const Values& in) const {
  // The exact spherical (slerp) normal at t = i/(m − 1): what bisection
  // approximates (every bisection point lies on it exactly).
  return span_reference(in, normc::slerp);
}

std::vector<std::string> Fig2_7Bench::domain_warnings(const Values& in) const {
  auto w = span_warnings(in, "the error estimate no longer bounds the error and z₀ < 0 is below the polynomial's "
                             "pieces");
  if (!cfg_.wide)
    for (auto& s : normc::angle_warnings(in, 45,
                                         "domain=thesis: the first halving's z₀ < √2 is outside the "
                                         "thesis's polynomial (its length error skews every later halving)"))
      w.push_back(s);
  return w;
}

std::vector<Table> Fig2_7Bench::sweep_analysis(std::size_t samples) {
  // Depth, clocks and error by span angle and length, and what the
  // appendix's power-of-two extension would cost instead (in double: the
  // extension with exact slerp between N_a and the extended end).
  Table t;
  const std::size_t per = std::clamp<std::size_t>(samples / 200, 3, 20);
  t.title = fmt::format("d = {}, {}: by span angle and length ({} spans per row)", cfg_.d, set_->name, per);
  t.columns = {"angle", "m", "K", "clocks", "clk/pixel", "max angle err", "max | |N| − 1 |", "appendix ext. angle err"};
  Rng rng(11);
  for (double ang : {10.0, 45.0, 90.0})
    for (int mv : {5, 16, 17, 100, 256}) {
      double ae = 0, le = 0, xe = 0;
      std::uint64_t clocks = 0;
      int depth = 0;
      for (std::size_t k = 0; k < per; ++k) {
        const normc::Vec a = normc::random_unit(rng), b = normc::at_angle(a, ang, rng);
        const Values in{{"na", {a[0], a[1], a[2]}}, {"nb", {b[0], b[1], b[2]}}, {"m", {double(mv)}}};
        clocks = run(in);
        // RgDu ends as Δt·2^K (exact shifts).
        depth = static_cast<int>(std::lround(std::log2(dev.rgdu.q.to_double() / dev.prom.data.to_double())));
        const auto h = outputs().at("n");
        const auto r = reference(in).at("n");
        int M = 1;
        while (M < mv - 1) M *= 2;
        const normc::Vec ext = normc::normalize(normc::lerp(a, b, static_cast<double>(M) / (mv - 1)));
        for (int i = 0; i < mv; ++i) {
          const normc::Vec hv{h[3 * i], h[3 * i + 1], h[3 * i + 2]}, rv{r[3 * i], r[3 * i + 1], r[3 * i + 2]};
          ae = std::max(ae, normc::angle_deg(hv, rv));
          le = std::max(le, std::fabs(normc::norm(hv) - 1));
          xe = std::max(xe, normc::angle_deg(normc::slerp(a, ext, static_cast<double>(i) / M), rv));
        }
      }
      t.rows.push_back({fmt::format("{:.0f}°", ang), std::to_string(mv), std::to_string(depth), std::to_string(clocks),
                        fmt::format("{:.2f}", static_cast<double>(clocks) / mv), fmt::format("{:.4f}°", ae),
                        fmt::format("{:.2e}", le), fmt::format("{:.3f}°", xe)});
    }
  return {t};
}

} // namespace hwsim::schematics
