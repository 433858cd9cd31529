// The bench of Fig. 2.7: a span's end normals and length in, the m pixel
// normals against the slerp normal, and depth, clocks and error by span angle
// and length.
#pragma once

#include "blocks/benches/bench.hpp"
#include "blocks/benches/params.hpp"
#include "blocks/figures/ch2/fig2_7.hpp"

namespace hwsim::schematics {

class Fig2_7Bench final : public Bench {
public:
  Fig2_7Bench(Simulator& sim, const Params& p);
  static const Info& static_info();
  /// The device's configuration from parameters coeffs, frac_bits, d, domain.
  static figures::Fig2_7::Config config(ParamReader& r);
  const Info& info() const override { return static_info(); }
  std::vector<PortSpec> ports() const override;
  void load(const Values& in) override;
  Values outputs() const override;
  Values reference(const Values& in) const override;
  microcode::Sequencer* sequencer() override { return &dev.seq; }
  std::map<std::string, std::string> parameters() const override;
  std::pair<std::string, std::vector<std::string>> sweep_variants() const override {
    return {"d", {"0.02", "0.005", "0.001"}};
  }
  std::vector<Values> sweep_inputs(std::size_t samples, std::uint64_t seed,
                                   const std::map<std::string, Range>& ranges) const override;
  std::vector<SweepDimension> sweep_dimensions() const override { return scalar_dimensions({"m"}); } // the end normals are drawn at random
  std::vector<Table> sweep_analysis(std::size_t samples) override;
  std::vector<std::string> domain_warnings(const Values& in) const override;

  const approx::CoeffSet& set() const { return *set_; }
  double threshold() const { return cfg_.d; }
  bool wide() const { return cfg_.wide; }
  int frac() const { return cfg_.frac; }

protected:
  std::string overrun() const override;

private:
  Fig2_7Bench(Simulator& sim, ParamReader r);
  const approx::CoeffSet* set_ = nullptr;
  figures::Fig2_7::Config cfg_;
  std::size_t m_ = 2;

public:
  figures::Fig2_7 dev;
};

} // namespace hwsim::schematics
