// MUL / ⊗ in the thesis figures: forms the full product of two words and
// requantises it to the output format with explicit rounding and overflow;
// optionally pipelined (latency registers after the product).
#pragma once

#include "hwsim/core/module.hpp"

#include <stdexcept>
#include <vector>

namespace hwsim::blocks {

class Multiplier final : public Module {
public:
  /// `latency` 0 is combinational (clk may then be left tied); each further
  /// stage adds one register clocked by clk.
  Multiplier(Module& parent, std::string name, Format fa, Format fb, Format fp,
             Quant quant = Quant::round_half_even, Overflow ovf = Overflow::saturate,
             unsigned latency = 0)
      : Module(parent, std::move(name)), clk(*this, "clk", Format::bit()), a(*this, "a", fa),
        b(*this, "b", fb), p(*this, "p", fp),
        // |a·b| < 2^(wa+wb); in 64 bits when that fits, through requantize() otherwise.
        rq_(fa.frac + fb.frac, fp, quant, ovf, fa.width + fb.width), stages_(latency, 0) {
    if (ovf == Overflow::error) throw std::invalid_argument("a multiplier wraps or saturates");
    if (fa.width + fb.width > 120) throw std::invalid_argument("multiplier operands wider than 120 bits together");
    if (latency == 0)
      process<&Multiplier::eval>(this, "eval").sensitive(a).sensitive(b).drives(p).emits<&Multiplier::emit_eval>();
    else
      process<&Multiplier::tick>(this, "tick", ProcessKind::clocked).on_rise(clk).reads(a).reads(b).drives(p)
          .emits<&Multiplier::emit_tick>();
  }

  In clk;   // clock of the pipeline registers (unused when latency is 0)
  In a;     // multiplicand
  In b;     // multiplier
  Signal p; // product, requantised
  unsigned latency() const { return static_cast<unsigned>(stages_.size()); }

private:
  std::uint64_t product() const {
    return rq_.fast() ? rq_(a.raw64() * b.raw64()) : rq_.general(a.raw() * b.raw());
  }
  void eval() { p.write(product()); }
  void tick() {
    // Shift the pipeline; the last stage is the output register.
    for (std::size_t i = stages_.size() - 1; i > 0; --i) stages_[i] = stages_[i - 1];
    stages_[0] = product();
    p.write(stages_.back());
  }
  // The product as an expression; empty if it needs more than 64 bits.
  std::string emit_product(Emitter& e) const {
    if (!rq_.fast())
      return e.requantize_wide(rq_, fmt::format("{} * {}", e.raw128(a), e.raw128(b)), a.format().width + b.format().width);
    return Emitter::requantize(rq_, fmt::format("{} * {}", e.raw(a), e.raw(b)));
  }
  void emit_eval(Emitter& e) const { e.write(p, emit_product(e)); }
  void emit_tick(Emitter& e) const {
    const std::string st = e.local();
    e.line(fmt::format("u64* const {} = {};", st, e.pointer(stages_.data(), "u64*")));
    for (std::size_t i = stages_.size() - 1; i > 0; --i) e.line(fmt::format("{0}[{1}] = {0}[{2}];", st, i, i - 1));
    e.line(fmt::format("{}[0] = {};", st, emit_product(e)));
    e.write(p, fmt::format("{}[{}]", st, stages_.size() - 1));
  }
  Requantizer rq_;
  std::vector<std::uint64_t> stages_;
};

} // namespace hwsim::blocks
