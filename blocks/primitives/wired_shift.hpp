// A wired shift ("montazhnyi zsuv"): multiplication by 2^k done by wiring —
// no clock, no logic, zero simulated time (one delta). When the output
// format keeps every bit (out.frac = in.frac − k, same width) it is exact;
// otherwise the dropped wires truncate toward −∞ and wrap, explicitly.
#pragma once

#include "hwsim/core/module.hpp"

namespace hwsim::blocks {

class WiredShift final : public Module {
public:
  /// y = x · 2^k, in format `out`.
  WiredShift(Module& parent, std::string name, Format in, int k, Format out)
      : Module(parent, std::move(name)), x(*this, "x", in), y(*this, "y", out), k_(k),
        rq_(in.frac - k, out, Quant::truncate, Overflow::wrap, in.width) {
    process<&WiredShift::eval>(this, "eval").sensitive(x).drives(y).emits<&WiredShift::emit_eval>();
  }
  /// The lossless form: same bits, binary point moved by k.
  WiredShift(Module& parent, std::string name, Format in, int k)
      : WiredShift(parent, std::move(name), in, k, Format{in.width, in.frac - k, in.is_signed}) {}

  In x;     // word in
  Signal y; // x · 2^k
  int shift() const { return k_; } ///< k

private:
  void eval() {
    y.write(rq_.fast() ? rq_(x.raw64()) : rq_.general(x.raw()));
  }
  void emit_eval(Emitter& e) const {
    e.write(y, rq_.fast() ? Emitter::requantize(rq_, e.raw(x)) : e.requantize_wide(rq_, e.raw128(x), x.format().width));
  }
  int k_;
  Requantizer rq_;
};

} // namespace hwsim::blocks
