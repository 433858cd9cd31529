// Fig. 3.3's bench.
#include "blocks/benches/ch3/fig3_3.hpp"

#include <cmath>

namespace hwsim::schematics {

const Info& Fig3_3Bench::static_info() {
  static const Info i{"fig3_3", "Fig. 3.3", "arccos x by a piecewise quadratic (Table 3.1), microcoded"};
  return i;
}

Fig3_3Bench::Fig3_3Bench(Simulator& sim, ParamReader r)
    : dev(sim, "fig3_3",
          {figures::Fig3_3::coefficient_rows(r.choice("coeffs", {"thesis", "fitted"})), r.whole("frac_bits", 16, 6, 28),
           r.program("fig3_3")}) {
  attach(dev, r);
}

std::vector<Pin> Fig3_3Bench::pins() const {
  return {
      input("x", {&dev.x}, "argument", -1, 1, "[−1, 1]", {0.3}),
      output("y", {&dev.psm.q}, "arccos x in radians (PSm.q)"),
  };
}

Values Fig3_3Bench::reference(const Values& in) const { return {{"y", {std::acos(in.at("x")[0])}}}; }

} // namespace hwsim::schematics
