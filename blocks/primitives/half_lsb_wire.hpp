// QX–QZ in Fig. 2.10's set-up: Q with a 1 wired half an output LSB below its
// lowest bit. No logic: on the wider bus Q's bits below 2^−F are zero, so the
// half is a tie to 1. A later truncation to F fraction bits (dropped wires)
// then rounds the sum to nearest, ties up, without an adder.
#pragma once

#include "blocks/primitives/op_sources.hpp"
#include "blocks/primitives/ops/half_lsb_wire.hpp"
#include "hwsim/core/module.hpp"

#include <stdexcept>

namespace hwsim::blocks {

class HalfLsbWire final : public Module {
public:
  HalfLsbWire(Module& parent, std::string name, const Signal& q, int round_frac, Format out)
      : Module(parent, std::move(name)), x(*this, "x", q.format()),
        y(*this, "y", out), op_{q.format(), round_frac, out} {
    // The tie must fall in the bits Q does not have, or it would be an adder.
    if (!(q.format().frac <= round_frac && round_frac < out.frac) || out.int_bits() < q.format().int_bits())
      throw std::invalid_argument("HalfLsbWire: the half LSB must lie below Q's lowest bit, on a bus that holds Q");
    x(q);
    cell(op_, op_sources());
    combinational<&ops::HalfLsbWire::eval>("eval", {x}, {y});
  }

  In x;     // Q (F fraction bits)
  Signal y; // Q + 2^−(F+1) on the wider bus

private:
  ops::HalfLsbWire op_;
};

} // namespace hwsim::blocks
