// Fig. 3.3's bench.
#include "blocks/benches/ch3/fig3_3.hpp"

#include <cmath>

namespace hwsim::schematics {

figures::Fig3_3::Config Fig3_3Bench::config(ParamReader& r) {
  return {figures::Fig3_3::coefficient_rows(r.choice("coeffs", {"thesis", "fitted"})), r.whole("frac_bits", 16, 6, 28),
          r.program("fig3_3")};
}

std::vector<Pin> Fig3_3Bench::pins() const {
  return {
      input("x", {&dev.x}, "argument", -1, 1, "[−1, 1]", {0.3}),
      output("y", {&dev.psm.q}, "arccos x in radians (PSm.q)"),
  };
}

Values Fig3_3Bench::reference(const Values& in) const { return {{"y", {std::acos(in.at("x")[0])}}}; }

} // namespace hwsim::schematics
