// The baseline's bench.
#include "blocks/benches/ch2/baseline_norm.hpp"

#include "blocks/benches/ch2/span_io.hpp"
#include "blocks/benches/ch2/norm_common.hpp"

namespace hwsim::schematics {

const Info& BaselineNormBench::static_info() {
  static const Info i{"baseline_norm", "baseline",
                      "conventional: linear interpolation, then 1/sqrt by PROM seed and Newton–Raphson"};
  return i;
}

figures::BaselineNorm::Config BaselineNormBench::config(ParamReader& r) {
  figures::BaselineNorm::Config c;
  c.frac = r.whole("frac_bits", 16, 4, 30);
  c.seed_bits = r.whole("seed_bits", 6, 3, 12);
  c.nr = r.whole("nr", 2, 0, 4);
  c.program = r.program("baseline_norm", figures::BaselineNorm::control_fields(),
                        figures::BaselineNorm::status_inputs());
  return c;
}

BaselineNormBench::BaselineNormBench(Simulator& sim, const Params& p)
    : BaselineNormBench(sim, ParamReader(p, "baseline_norm")) {}

BaselineNormBench::BaselineNormBench(Simulator& sim, ParamReader r)
    : cfg_(config(r)), dev(sim, "baseline_norm", cfg_) {
  r.finish();
  attach(dev);
}

std::vector<PortSpec> BaselineNormBench::ports() const {
  const Format f = dev.nax.format();
  return {
      {"na", true, Shape::vector3, f, "left end normal N_a (x,y,z)", -1, 1, "unit vectors at most 90° apart", {0.6, 0.8, 0.0}},
      {"nb", true, Shape::vector3, f, "right end normal N_b (x,y,z)", -1, 1, "unit vectors at most 90° apart", {0.0, 0.6, 0.8}},
      {"m", true, Shape::scalar, dev.m.format(), "span length in pixels, both ends included", 2, 256, "2–256", {16}},
      {"n", false, Shape::vector_span, f, "the m pixel normals, x y z per pixel (OUT)", 0, 0, "", {}},
  };
}

std::map<std::string, std::string> BaselineNormBench::parameters() const {
  return {{"frac_bits", std::to_string(cfg_.frac)},
          {"seed_bits", std::to_string(cfg_.seed_bits)},
          {"nr", std::to_string(cfg_.nr)}};
}

void BaselineNormBench::load(const Values& in) {
  const auto& a = get(in, "na", 3);
  const auto& b = get(in, "nb", 3);
  const int mv = normc::span_length(in);
  load_ends(dev, a, b, mv);
  m_ = static_cast<std::size_t>(mv);
  for (std::size_t i = 0; i < 3; ++i) dev.out[i].clear(m_ + 1);
}

Values BaselineNormBench::outputs() const {
  refuse_overrun();
  return {{"n", normc::interleave(dev.out.x, dev.out.y, dev.out.z, m_)}};
}

std::string BaselineNormBench::overrun() const { return span_overrun("OUT", dev.out.x, dev.out.y, dev.out.z, m_); }

Values BaselineNormBench::reference(const Values& in) const {
  // Classic normalised linear interpolation, normalize(N_a + t(N_b − N_a)) at
  // t = i/(m − 1): what this hardware computes, without its rounding. (Its
  // distance from the slerp normal is the method's, not the hardware's: at
  // 90° it is |atan(t/(1 − t)) − t·90°|, at most 4.07° where 1/((1 − t)² + t²)
  // = π/2, t = (1 ± √(4/π − 1))/2 ≈ 0.24, 0.76; see docs/THESIS.md §3.1 and fig2_7's reference.)
  const normc::Vec a = normc::vec_of(in, "na"), b = normc::vec_of(in, "nb");
  const int mv = normc::span_length(in);
  std::vector<double> n;
  for (int i = 0; i < mv; ++i) {
    const normc::Vec v = normc::normalize(normc::lerp(a, b, mv > 1 ? static_cast<double>(i) / (mv - 1) : 0.0));
    n.insert(n.end(), v.begin(), v.end());
  }
  return {{"n", n}};
}

std::vector<std::string> BaselineNormBench::domain_warnings(const Values& in) const {
  auto w = Bench::domain_warnings(in);
  for (auto& s : normc::unit_warnings(in, {"na", "nb"})) w.push_back(s);
  for (auto& s : normc::angle_warnings(in, 90, "the sweep's domain; the hardware itself works up to about 170°"))
    w.push_back(s);
  return w;
}

std::vector<Values> BaselineNormBench::sweep_inputs(std::size_t samples, std::uint64_t seed,
                                                    const std::map<std::string, Range>& ranges) const {
  return normc::span_sweep_inputs(samples, seed, ranges, 90);
}

} // namespace hwsim::schematics
