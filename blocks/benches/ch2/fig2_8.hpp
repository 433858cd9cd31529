// The bench of Fig. 2.8: N_l, N_p, N_c in, G, P, Q against the printed
// formulas in double.
#pragma once

#include "blocks/benches/figure_bench.hpp"
#include "blocks/benches/params.hpp"
#include "blocks/figures/ch2/fig2_8.hpp"

namespace hwsim::schematics {

class Fig2_8Bench final : public FigureBench<Fig2_8Bench> {
public:
  Fig2_8Bench(Simulator& sim, const Params& p);
  static const Info& static_info();
  std::vector<PortSpec> ports() const override;
  void load(const Values& in) override;
  Values outputs() const override;
  Values reference(const Values& in) const override;
  std::map<std::string, std::string> parameters() const override;

private:
  Fig2_8Bench(Simulator& sim, ParamReader r);
  int frac_;

public:
  figures::Fig2_8 dev;
};

} // namespace hwsim::schematics
