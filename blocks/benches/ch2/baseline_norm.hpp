// The bench of the conventional baseline: a span's end normals and length in,
// the m pixel normals against normalize(N_a + t(N_b − N_a)).
#pragma once

#include "blocks/benches/bench.hpp"
#include "blocks/benches/params.hpp"
#include "blocks/figures/ch2/baseline_norm.hpp"

namespace hwsim::schematics {

class BaselineNormBench final : public Bench {
public:
  BaselineNormBench(Simulator& sim, const Params& p);
  static const Info& static_info();
  /// The device's configuration from parameters frac_bits, seed_bits, nr.
  static figures::BaselineNorm::Config config(ParamReader& r);
  const Info& info() const override { return static_info(); }
  std::vector<PortSpec> ports() const override;
  void load(const Values& in) override;
  Values outputs() const override;
  Values reference(const Values& in) const override;
  microcode::Sequencer* sequencer() override { return &dev.seq; }
  std::map<std::string, std::string> parameters() const override;
  std::pair<std::string, std::vector<std::string>> sweep_variants() const override { return {"nr", {"1", "2", "3"}}; }
  std::vector<Values> sweep_inputs(std::size_t samples, std::uint64_t seed,
                                   const std::map<std::string, Range>& ranges) const override;
  std::vector<SweepDimension> sweep_dimensions() const override { return scalar_dimensions({"m"}); } // the end normals are drawn at random
  std::vector<std::string> domain_warnings(const Values& in) const override;

protected:
  std::string overrun() const override;

private:
  BaselineNormBench(Simulator& sim, ParamReader r);
  figures::BaselineNorm::Config cfg_;
  std::size_t m_ = 2;

public:
  figures::BaselineNorm dev;
};

} // namespace hwsim::schematics
