// A wired constant (a tie to 0/1, a coefficient fixed "by wiring" on an input).
#pragma once

#include "blocks/primitives/op_sources.hpp"
#include "blocks/primitives/ops/constant.hpp"
#include "hwsim/core/module.hpp"

namespace hwsim::blocks {

class Constant final : public Module {
public:
  Constant(Module& parent, std::string name, Format f, std::uint64_t bits)
      : Module(parent, std::move(name)), y(*this, "y", f, bits), op_{f, bits & f.mask()} {
    cell(op_, op_sources());
    combinational<&ops::Constant::drive>("drive", {y});
  }
  /// The constant nearest `value` (round half even); throws if it does not fit.
  static std::uint64_t bits_for(Format f, double value) { return from_double(value, f).bits; }

  Signal y; // the constant word

private:
  ops::Constant op_;
};

} // namespace hwsim::blocks
