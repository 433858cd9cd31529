// QX–QZ in Fig. 2.10's set-up: Q with a 1 wired half an output LSB below its
// lowest bit. No logic: on the wider bus Q's bits below 2^−F are zero, so the
// half is a tie to 1. A later truncation to F fraction bits (dropped wires)
// then rounds the sum to nearest, ties up, without an adder.
#pragma once

#include "hwsim/core/module.hpp"

#include <stdexcept>

namespace hwsim::blocks {

class HalfLsbWire final : public Module {
public:
  HalfLsbWire(Module& parent, std::string name, const Signal& q, int round_frac, Format out)
      : Module(parent, std::move(name)), x(*this, "x", q.format()), y(*this, "y", out),
        shift_(out.frac - q.format().frac), half_(0) {
    // The tie must fall in the bits Q does not have, or it would be an adder.
    if (!(q.format().frac <= round_frac && round_frac < out.frac) || out.int_bits() < q.format().int_bits())
      throw std::invalid_argument("HalfLsbWire: the half LSB must lie below Q's lowest bit, on a bus that holds Q");
    half_ = (i128)1 << (out.frac - round_frac - 1);
    x(q);
    process<&HalfLsbWire::eval>(this, "eval").sensitive(x).drives(y).emits<&HalfLsbWire::emit_eval>();
  }

  In x;     // Q (F fraction bits)
  Signal y; // Q + 2^−(F+1) on the wider bus

private:
  void eval() { y.write_raw(x.raw() * ((i128)1 << shift_) + half_); }
  void emit_eval(Emitter& e) const {
    // In 64 bits when the shifted word and the half fit 62.
    if (x.format().width + shift_ > 62) return e.decline("a bus wider than 62 bits");
    e.write(y, fmt::format("(u64)({} * {} + {})", e.raw(x), Emitter::i64(std::int64_t{1} << shift_),
                           Emitter::i64(static_cast<std::int64_t>(half_))));
  }
  int shift_;
  i128 half_;
};

} // namespace hwsim::blocks
