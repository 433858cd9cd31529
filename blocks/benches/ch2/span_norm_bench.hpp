// What the benches of the two span normalisers that stream one normal a
// clock into OUT (the baseline, Fig. 2.7) share: the ports (N_a, N_b, m in;
// the m normals out), loading a span and clearing OUT, reading it back, the
// overrun check, the sweep over span length and angle, and the shape of the
// reference and of the domain warnings. Each derived bench adds its device,
// parameters, reference curve and analyses.
#pragma once

#include "blocks/benches/bench.hpp"
#include "blocks/benches/ch2/norm_common.hpp"
#include "blocks/figures/ch2/span_normals.hpp"

namespace hwsim::schematics {

class SpanNormalsBench : public Bench {
public:
  std::vector<PortSpec> ports() const override;
  void load(const Values& in) override;
  Values outputs() const override;
  std::vector<Values> sweep_inputs(std::size_t samples, std::uint64_t seed,
                                   const std::map<std::string, Range>& ranges) const override;
  std::vector<SweepDimension> sweep_dimensions() const override {
    return scalar_dimensions({"m"});
  } // the end normals are drawn at random

protected:
  SpanNormalsBench() = default;
  /// The derived bench's device; attaches the bench (Bench::attach).
  void attach(figures::SpanNormals& dev, const ParamReader& r);
  /// The end normals' domain, as the port table states it.
  virtual std::string ends_domain() const { return "unit vectors at most 90° apart"; }
  std::string overrun() const override;

  /// The m reference normals `at(N_a, N_b, t)` at t = i/(m − 1), x y z per pixel.
  static Values span_reference(const Values& in, normc::Vec (*at)(const normc::Vec&, const normc::Vec&, double));
  /// The base's warnings, then non-unit ends, then an angle past 90° (`why`
  /// says what goes wrong there).
  std::vector<std::string> span_warnings(const Values& in, const std::string& why) const;

private:
  figures::SpanNormals* span_ = nullptr;
  std::size_t m_ = 2;
};

} // namespace hwsim::schematics
