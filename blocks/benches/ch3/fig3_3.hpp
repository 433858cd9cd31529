// The bench of Fig. 3.3: x in, arccos x against std::acos, the thesis's
// Table 3.1 or the fitted coefficients.
#pragma once

#include "blocks/benches/figure_bench.hpp"
#include "blocks/benches/params.hpp"
#include "blocks/figures/ch3/fig3_3.hpp"

namespace hwsim::schematics {

class Fig3_3Bench final : public FigureBench<Fig3_3Bench> {
public:
  Fig3_3Bench(Simulator& sim, const Params& p);
  static const Info& static_info();
  std::vector<PortSpec> ports() const override;
  void load(const Values& in) override;
  Values outputs() const override;
  Values reference(const Values& in) const override;
  std::map<std::string, std::string> parameters() const override;
  std::pair<std::string, std::vector<std::string>> sweep_variants() const override {
    return {"coeffs", {"thesis", "fitted"}};
  }

private:
  Fig3_3Bench(Simulator& sim, ParamReader r);
  std::string set_;
  int frac_;

public:
  figures::Fig3_3 dev;
};

} // namespace hwsim::schematics
