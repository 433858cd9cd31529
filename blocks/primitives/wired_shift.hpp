// A wired shift ("montazhnyi zsuv"): multiplication by 2^k done by wiring —
// no clock, no logic, zero simulated time (one delta). When the output
// format keeps every bit (out.frac = in.frac − k, same width) it is exact;
// otherwise the dropped wires truncate toward −∞ and wrap, explicitly.
#pragma once

#include "blocks/primitives/op_sources.hpp"
#include "blocks/primitives/ops/wired_shift.hpp"
#include "hwsim/core/module.hpp"

namespace hwsim::blocks {

class WiredShift final : public Module {
public:
  /// y = x · 2^k, in format `out`.
  WiredShift(Module& parent, std::string name, Format in, int k, Format out)
      : Module(parent, std::move(name)), x(*this, "x", in), y(*this, "y", out), op_{in, k, out} {
    cell(op_, op_sources());
    combinational<&ops::WiredShift::eval>("eval", {x}, {y});
  }
  /// The lossless form: same bits, binary point moved by k.
  WiredShift(Module& parent, std::string name, Format in, int k)
      : WiredShift(parent, std::move(name), in, k, Format{in.width, in.frac - k, in.is_signed}) {}

  In x;                               // word in
  Signal y;                           // x · 2^k
  int shift() const { return op_.k; } ///< k

private:
  ops::WiredShift op_;
};

} // namespace hwsim::blocks
