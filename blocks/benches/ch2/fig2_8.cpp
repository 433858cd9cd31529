// Fig. 2.8's bench.
#include "blocks/benches/ch2/fig2_8.hpp"

#include <cmath>

namespace hwsim::schematics {

std::vector<Pin> Fig2_8Bench::pins() const {
  const double r = 1 / std::sqrt(2.0);
  const auto& l = dev.gpq; // lanes x, y, z
  return {
      input("na", {&dev.nax, &dev.nay, &dev.naz}, "left end normal N_l (x,y,z)", -1, 1, "unit vector", {1, 0, 0}),
      input("nb", {&dev.nbx, &dev.nby, &dev.nbz}, "right end normal N_p (x,y,z)", -1, 1, "unit vector", {0, 1, 0}),
      input("nc", {&dev.ncx, &dev.ncy, &dev.ncz}, "centre normal N_c (x,y,z)", -1, 1, "unit vector", {r, r, 0}),
      output("g", {&l.x.g(), &l.y.g(), &l.z.g()}, "G = 2N_l + 2N_p − 4N_c (GPQ.*.Sm2)"),
      output("p", {&l.x.p(), &l.y.p(), &l.z.p()}, "P = 4N_c − N_p − 3N_l (GPQ.*.Sm5)"),
      output("q", {&l.x.q(), &l.y.q(), &l.z.q()}, "Q = N_l (GPQ.*.Wl)"),
  };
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
