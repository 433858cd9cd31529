// Fig. 2.4 — the dot product of two unit vectors (cos ψ): three multipliers
// and the adder Sm. Combinational.
#pragma once

#include "blocks/primitives/multi_operand_adder.hpp"
#include "blocks/primitives/multiplier.hpp"
#include "blocks/figures/schematic.hpp"

namespace hwsim::schematics {

class Fig2_4 final : public Schematic {
public:
  Fig2_4(Simulator& sim, const Params& p);
  static const Info& static_info();
  const Info& info() const override { return static_info(); }
  std::vector<PortSpec> ports() const override;
  void load(const Values& in) override;
  Values outputs() const override;
  Values reference(const Values& in) const override;
  std::map<std::string, std::string> parameters() const override;

  Signal ax, ay, az; // vector a, components
  Signal bx, by, bz; // vector b, components
  blocks::Multiplier mul1, mul2, mul3; // ax·bx, ay·by, az·bz
  blocks::MultiOperandAdder sm;         // Σ of the three products

private:
  int frac_;
};

} // namespace hwsim::schematics
