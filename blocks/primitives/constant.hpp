// A wired constant (a tie to 0/1, a coefficient fixed "by wiring" on an input).
#pragma once

#include "hwsim/core/module.hpp"

namespace hwsim::blocks {

class Constant final : public Module {
public:
  Constant(Module& parent, std::string name, Format f, std::uint64_t bits)
      : Module(parent, std::move(name)), y(*this, "y", f, bits), bits_(bits & f.mask()) {
    process<&Constant::drive>(this, "drive").drives(y).emits<&Constant::emit_drive>();
  }
  /// The constant nearest `value` (round half even); throws if it does not fit.
  static std::uint64_t bits_for(Format f, double value) { return from_double(value, f).bits; }

  Signal y; // the constant word

private:
  void drive() { y.write(bits_); }
  void emit_drive(Emitter& e) const { e.write(y, Emitter::u64(bits_)); }
  std::uint64_t bits_;
};

} // namespace hwsim::blocks
