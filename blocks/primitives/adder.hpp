// Sm in the thesis figures: a W-bit adder / subtractor. Subtraction is the
// hardware's: b inverted (sub = 1) plus a carry-in of 1 (cin = 1), so a
// subtractor is an adder with both held at 1. Inputs are sign- or
// zero-extended to the sum's width; all three words share one binary point.
#pragma once

#include "blocks/primitives/op_sources.hpp"
#include "blocks/primitives/ops/adder.hpp"
#include "hwsim/core/module.hpp"

#include <stdexcept>

namespace hwsim::blocks {

namespace detail {
inline void require_aligned(const Format& in, const Format& out, const char* what) {
  if (in.frac != out.frac || in.width > out.width)
    throw std::invalid_argument(std::string(what) + " must share the sum's binary point and be no wider");
}
} // namespace detail

class Adder final : public Module {
public:
  Adder(Module& parent, std::string name, Format fa, Format fb, Format fsum, Overflow ovf = Overflow::wrap)
      : Module(parent, std::move(name)), a(*this, "a", fa), b(*this, "b", fb), cin(*this, "cin", Format::bit()),
        sub(*this, "sub", Format::bit()), sum(*this, "sum", fsum), co(*this, "co", Format::bit()),
        sign(*this, "sign", Format::bit()), op_{fa, fb, fsum, ovf} {
    detail::require_aligned(fa, fsum, "adder input a");
    detail::require_aligned(fb, fsum, "adder input b");
    if (ovf == Overflow::error) throw std::invalid_argument("an adder wraps or saturates");
    cell(op_, op_sources());
    combinational<&ops::Adder::eval>("eval", {a, b, cin, sub}, {sum, co, sign});
  }
  Adder(Module& parent, std::string name, Format f, Overflow ovf = Overflow::wrap)
      : Adder(parent, std::move(name), f, f, f, ovf) {}
  /// Ties sub and cin to `zero` (a constant 0): a + b.
  void adds(const Signal& zero) {
    cin(zero);
    sub(zero);
  }
  /// Ties sub and cin to `one` (a constant 1): a − b, the subtractor.
  void subtracts(const Signal& one) {
    sub(one);
    cin(one);
  }

  In a;        // augend
  In b;        // addend (inverted when sub = 1)
  In cin;      // carry in (1 with sub = 1 makes a − b)
  In sub;      // subtract mode: invert b
  Signal sum;  // a ± b, wrapped or saturated to the sum's format
  Signal co;   // carry out of the top bit
  Signal sign; // top bit of sum

private:
  ops::Adder op_;
};

} // namespace hwsim::blocks
