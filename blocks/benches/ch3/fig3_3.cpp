// Fig. 3.3's bench.
#include "blocks/benches/ch3/fig3_3.hpp"

#include <cmath>

namespace hwsim::schematics {

const Info& Fig3_3Bench::static_info() {
  static const Info i{"fig3_3", "Fig. 3.3", "arccos x by a piecewise quadratic (Table 3.1), microcoded"};
  return i;
}

Fig3_3Bench::Fig3_3Bench(Simulator& sim, const Params& p) : Fig3_3Bench(sim, ParamReader(p, "fig3_3")) {}

Fig3_3Bench::Fig3_3Bench(Simulator& sim, ParamReader r)
    : set_(r.choice("coeffs", {"thesis", "fitted"})), frac_(r.whole("frac_bits", 16, 6, 28)),
      dev(sim, "fig3_3",
          {figures::Fig3_3::coefficient_rows(set_), frac_,
           r.program("fig3_3", figures::Fig3_3::control_fields(), figures::Fig3_3::status_inputs())}) {
  r.finish();
  attach(dev);
}

std::vector<PortSpec> Fig3_3Bench::ports() const {
  return {
      {"x", true, Shape::scalar, dev.x.format(), "argument", -1, 1, "[−1, 1]", {0.3}},
      {"y", false, Shape::scalar, dev.psm.q.format(), "arccos x in radians (PSm.q)", 0, 0, "", {}},
  };
}

std::map<std::string, std::string> Fig3_3Bench::parameters() const {
  return {{"coeffs", set_}, {"frac_bits", std::to_string(frac_)}};
}

void Fig3_3Bench::load(const Values& in) { put(dev.x, "x", get(in, "x", 1)[0]); }

Values Fig3_3Bench::outputs() const { return {{"y", {dev.psm.q.to_double()}}}; }

Values Fig3_3Bench::reference(const Values& in) const { return {{"y", {std::acos(in.at("x")[0])}}}; }

} // namespace hwsim::schematics
