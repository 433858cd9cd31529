// Fig. 2.4's bench.
#include "blocks/benches/ch2/fig2_4.hpp"

#include <cmath>
#include <fmt/format.h>

namespace hwsim::schematics {

std::vector<Pin> Fig2_4Bench::pins() const {
  return {
      input("a", {dev.a[0].get(), dev.a[1].get(), dev.a[2].get()}, "unit vector N_a (x,y,z)", -1, 1,
            "components in [−1, 1]", {0.6, 0.8, 0.0}),
      input("b", {dev.b[0].get(), dev.b[1].get(), dev.b[2].get()}, "unit vector N_b (x,y,z)", -1, 1,
            "components in [−1, 1]", {0.0, 0.6, 0.8}),
      output("dot", {&dev.dot()}, "a·b = cos ψ (Sm.sum)"),
  };
}

Values Fig2_4Bench::reference(const Values& in) const {
  const auto& a = in.at("a");
  const auto& b = in.at("b");
  return {{"dot", {a[0] * b[0] + a[1] * b[1] + a[2] * b[2]}}};
}

std::vector<std::string> Fig2_4Bench::domain_warnings(const Values& in) const {
  auto w = Bench::domain_warnings(in);
  auto a = in.find("a"), b = in.find("b");
  if (a == in.end() || b == in.end() || a->second.size() != 3 || b->second.size() != 3) return w;
  // Sm saturates at the ends of s2.F: a sum of products beyond them (only
  // for vectors longer than 1, whose dot product may reach 3) is clipped.
  const Format f = dev.dot().format();
  const double exact = a->second[0] * b->second[0] + a->second[1] * b->second[1] + a->second[2] * b->second[2];
  if (exact > f.max_value() || exact < f.min_value())
    w.push_back(fmt::format("a·b = {} is outside Sm's range [{}, {}]: the sum saturates to {} (a and b are not unit "
                            "vectors)",
                            exact, f.min_value(), f.max_value(), exact > 0 ? f.max_value() : f.min_value()));
  return w;
}

} // namespace hwsim::schematics
