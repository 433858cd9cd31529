// The bench of Fig. 2.4: a and b in, a·b against the exact dot product, and a
// warning where the sum saturates (non-unit inputs whose products add past ±2).
#pragma once

#include "blocks/benches/figure_bench.hpp"
#include "blocks/benches/params.hpp"
#include "blocks/figures/ch2/fig2_4.hpp"

namespace hwsim::schematics {

class Fig2_4Bench final : public FigureBench<Fig2_4Bench> {
public:
  Fig2_4Bench(Simulator& sim, const Params& p);
  static const Info& static_info();
  std::vector<PortSpec> ports() const override;
  void load(const Values& in) override;
  Values outputs() const override;
  Values reference(const Values& in) const override;
  std::map<std::string, std::string> parameters() const override;
  std::vector<std::string> domain_warnings(const Values& in) const override;

private:
  Fig2_4Bench(Simulator& sim, ParamReader r);
  int frac_;

public:
  figures::Fig2_4 dev;
};

} // namespace hwsim::schematics
