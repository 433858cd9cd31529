// The baseline's bench.
#include "blocks/benches/ch2/baseline_norm.hpp"

namespace hwsim::schematics {

figures::BaselineNorm::Config BaselineNormBench::config(ParamReader& r) {
  figures::BaselineNorm::Config c;
  c.frac = r.whole("frac_bits", 16, 4, 30);
  c.seed_bits = r.whole("seed_bits", 6, 3, 12);
  c.nr = r.whole("nr", 2, 0, 4);
  c.program = r.program("baseline_norm");
  return c;
}

Values BaselineNormBench::reference(const Values& in) const {
  // Classic normalised linear interpolation, normalize(N_a + t(N_b − N_a)) at
  // t = i/(m − 1): what this hardware computes, without its rounding. (Its
  // distance from the slerp normal is the method's, not the hardware's: at
  // 90° it is |atan(t/(1 − t)) − t·90°|, at most 4.07° where 1/((1 − t)² + t²)
  // = π/2, t = (1 ± √(4/π − 1))/2 ≈ 0.24, 0.76; see docs/THESIS.md §3.1 and fig2_7's reference.)
  return span_reference(
      in, [](const normc::Vec& a, const normc::Vec& b, double t) { return normc::normalize(normc::lerp(a, b, t)); });
}

std::vector<std::string> BaselineNormBench::domain_warnings(const Values& in) const {
  return span_warnings(in, "the sweep's domain; the hardware itself works up to about 170°");
}

} // namespace hwsim::schematics
