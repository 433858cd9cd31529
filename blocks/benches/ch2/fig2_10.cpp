// Fig. 2.10's bench.
#include "blocks/benches/ch2/fig2_10.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace hwsim::schematics {

double Fig2_10Bench::accumulated_bound(unsigned i, double dt) const {
  const double u = std::ldexp(1.0, -(formats().F + figures::quad::kFdGuardBits + 1));
  return u * (1 + dt) * static_cast<double>(i) * static_cast<double>(i);
}

std::vector<Table> Fig2_10Bench::scheme_analysis(std::size_t samples) {
  // Rg2 before the output rounding, pixel by pixel, against the exact
  // quadratic at t = iΔ with the hardware's own G, P, Q' (long double holds
  // the Y-bit words and their products exactly enough: 64-bit mantissa).
  Rng rng(20251213);
  const double lsb = formats().unit().lsb();
  const std::size_t per = std::clamp<std::size_t>(samples / 500, 2, 10);
  Table t;
  t.title = "Forward differences: Rg2's accumulated rounding before the output rounding, against the bound "
            "2^−(Y+1)(1 + Δt)(m − 1)² (Y = F + 18), in output LSBs";
  t.columns = {"m", "spans", "max |Rg2 − quadratic(iΔt)|", "bound", "at pixel"};
  const Signal* na[3] = {&dev.nax, &dev.nay, &dev.naz};
  for (int mv : {2, 3, 16, 64, 128, 256, 511}) {
    double worst = 0, dt = 0;
    int at = 0;
    for (std::size_t k = 0; k < per; ++k) {
      const double ang = k == 0 ? 90.0 : rng.uniform(0, 90);
      const quad::Vec a = quad::random_unit(rng), b = quad::at_angle(a, ang, rng);
      begin({{"na", {a[0], a[1], a[2]}}, {"nb", {b[0], b[1], b[2]}}, {"m", {double(mv)}}});
      const auto c = hardware_coeffs();
      const long double dt_hw = dt = delta_t();
      const Signal& valid = dev.seq.control("OUT.valid");
      int i = 0;
      do {
        if (valid.bit()) {
          const long double ti = i * dt_hw;
          for (int j = 0; j < 3; ++j) {
            const auto jj = static_cast<std::size_t>(j);
            const long double q = static_cast<long double>(na[j]->to_double()) + std::ldexp(1.0L, -(formats().F + 1));
            const long double exact = q + c.p[jj] * ti + c.g[jj] * ti * ti;
            const double e = static_cast<double>(std::fabs(
                                 dev.lane(j).rg2.q.format().to_long_double(dev.lane(j).rg2.q.read()) - exact)) /
                             lsb;
            if (e > worst) worst = e, at = i;
          }
          ++i;
        }
        step_clock();
      } while (!finished());
    }
    t.rows.push_back({std::to_string(mv), std::to_string(per), fmt::format("{:.4f}", worst),
                      fmt::format("{:.4f}", accumulated_bound(static_cast<unsigned>(mv - 1), dt) / lsb),
                      std::to_string(at)});
  }
  return {t};
}

} // namespace hwsim::schematics
