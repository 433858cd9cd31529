// The span normalisers' shared bench (span_norm_bench.hpp).
#include "blocks/benches/ch2/span_norm_bench.hpp"

#include "blocks/benches/ch2/span_io.hpp"

namespace hwsim::schematics {

void SpanNormalsBench::attach(figures::SpanNormals& dev, const ParamReader& r) {
  span_ = &dev;
  Bench::attach(dev, r);
}

std::vector<PortSpec> SpanNormalsBench::ports() const {
  const Format f = span_->nax.format();
  const std::string dom = ends_domain();
  return {
      // clang-format off
      {"na", true, Shape::vector3, f, "left end normal N_a (x,y,z)", -1, 1, dom, {0.6, 0.8, 0.0}},
      {"nb", true, Shape::vector3, f, "right end normal N_b (x,y,z)", -1, 1, dom, {0.0, 0.6, 0.8}},
      {"m", true, Shape::scalar, span_->m.format(), "span length in pixels, both ends included", 2, 256, "2–256", {16}},
      {"n", false, Shape::vector_span, f, "the m pixel normals, x y z per pixel (OUT)", 0, 0, "", {}},
      // clang-format on
  };
}

void SpanNormalsBench::load(const Values& in) {
  const auto& a = get(in, "na", 3);
  const auto& b = get(in, "nb", 3);
  const int mv = normc::span_length(in);
  load_ends(*span_, a, b, mv);
  m_ = static_cast<std::size_t>(mv);
  for (blocks::Sink* s : span_->sinks()) s->clear(m_ + 1);
}

Values SpanNormalsBench::outputs() const {
  refuse_overrun();
  const auto out = span_->sinks();
  return {{"n", normc::interleave(*out[0], *out[1], *out[2], m_)}};
}

std::string SpanNormalsBench::overrun() const {
  const auto out = span_->sinks();
  return span_overrun("OUT", *out[0], *out[1], *out[2], m_);
}

std::vector<Values> SpanNormalsBench::sweep_inputs(std::size_t samples, std::uint64_t seed,
                                                   const std::map<std::string, Range>& ranges) const {
  return normc::span_sweep_inputs(samples, seed, ranges, 0, 90);
}

Values SpanNormalsBench::span_reference(const Values& in,
                                        normc::Vec (*at)(const normc::Vec&, const normc::Vec&, double)) {
  const normc::Vec a = normc::vec_of(in, "na"), b = normc::vec_of(in, "nb");
  const int mv = normc::span_length(in);
  std::vector<double> n;
  for (int i = 0; i < mv; ++i) {
    const normc::Vec v = at(a, b, mv > 1 ? static_cast<double>(i) / (mv - 1) : 0.0);
    n.insert(n.end(), v.begin(), v.end());
  }
  return {{"n", n}};
}

std::vector<std::string> SpanNormalsBench::span_warnings(const Values& in, const std::string& why) const {
  auto w = Bench::domain_warnings(in);
  for (auto& s : normc::unit_warnings(in, {"na", "nb"})) w.push_back(s);
  for (auto& s : normc::angle_warnings(in, 90, why)) w.push_back(s);
  return w;
}

} // namespace hwsim::schematics
