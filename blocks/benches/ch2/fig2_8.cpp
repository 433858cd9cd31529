// Fig. 2.8's bench.
#include "blocks/benches/ch2/fig2_8.hpp"

#include <cmath>

namespace hwsim::schematics {

const Info& Fig2_8Bench::static_info() {
  static const Info i{"fig2_8", "Fig. 2.8", "G, P, Q of quadratic interpolation from N_l, N_p, N_c (adders only)"};
  return i;
}

Fig2_8Bench::Fig2_8Bench(Simulator& sim, const Params& p) : Fig2_8Bench(sim, ParamReader(p, "fig2_8")) {}

Fig2_8Bench::Fig2_8Bench(Simulator& sim, ParamReader r) : frac_(r.whole("frac_bits", 16, 4, 30)), dev(sim, "fig2_8", frac_) {
  r.finish();
  attach(dev);
}

std::vector<PortSpec> Fig2_8Bench::ports() const {
  const Format u = dev.nax.format(), w = dev.gpq.x.g().format();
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

std::map<std::string, std::string> Fig2_8Bench::parameters() const { return {{"frac_bits", std::to_string(frac_)}}; }

void Fig2_8Bench::load(const Values& in) {
  const auto& a = get(in, "na", 3);
  const auto& b = get(in, "nb", 3);
  const auto& c = get(in, "nc", 3);
  put(dev.nax, "na", a[0]); put(dev.nay, "na", a[1]); put(dev.naz, "na", a[2]);
  put(dev.nbx, "nb", b[0]); put(dev.nby, "nb", b[1]); put(dev.nbz, "nb", b[2]);
  put(dev.ncx, "nc", c[0]); put(dev.ncy, "nc", c[1]); put(dev.ncz, "nc", c[2]);
}

Values Fig2_8Bench::outputs() const {
  Values v;
  for (int i = 0; i < 3; ++i) {
    v["g"].push_back(dev.gpq.lane(i).g().to_double());
    v["p"].push_back(dev.gpq.lane(i).p().to_double());
    v["q"].push_back(dev.gpq.lane(i).q().to_double());
  }
  return v;
}

Values Fig2_8Bench::reference(const Values& in) const {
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

} // namespace hwsim::schematics
