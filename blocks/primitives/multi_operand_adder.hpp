// Sm with more than two operands (Fig. 2.4 sums three products in one Sm): a
// multi-operand adder on a common binary point, wrapping or saturating.
#pragma once

#include "blocks/primitives/adder.hpp"

#include <memory>
#include <vector>

namespace hwsim::blocks {

class MultiOperandAdder final : public Module {
public:
  MultiOperandAdder(Module& parent, std::string name, Format fin, unsigned operands, Format fsum,
                    Overflow ovf = Overflow::wrap)
      : Module(parent, std::move(name)), sum(*this, "sum", fsum), ovf_(ovf) {
    detail::require_aligned(fin, fsum, "adder operand");
    if (operands < 2) throw std::invalid_argument("a multi-operand adder needs two operands or more");
    if (ovf == Overflow::error) throw std::invalid_argument("an adder wraps or saturates");
    auto& p = process<&MultiOperandAdder::eval>(this, "eval");
    for (unsigned i = 0; i < operands; ++i) {
      in_.push_back(std::make_unique<In>(*this, "in" + std::to_string(i), fin));
      p.sensitive(*in_.back());
    }
    p.drives(sum).emits<&MultiOperandAdder::emit_eval>();
    int log_n = 0;
    while ((1u << log_n) < operands) ++log_n;
    fast_ = w_.fits && fin.width + log_n <= 62;
  }

  In& in(unsigned i) { return *in_.at(i); }
  unsigned operands() const { return static_cast<unsigned>(in_.size()); }
  Signal sum; // Σ in_i

private:
  void eval() {
    if (fast_) {
      // Every operand and partial sum fits 62 bits: |Σ| < n·2^w ≤ 2^62.
      std::int64_t s = 0;
      for (auto& i : in_) s += i->raw64();
      sum.write(ovf_ == Overflow::saturate ? w_.saturate(s) : static_cast<std::uint64_t>(s) & w_.mask);
      return;
    }
    i128 s = 0;
    for (auto& i : in_) s += i->raw();
    const Format& f = sum.format();
    sum.write(ovf_ == Overflow::saturate ? requantize(s, f.frac, f, Quant::truncate, Overflow::saturate).bits
                                         : f.bits_of(s));
  }
  void emit_eval(Emitter& e) const {
    if (!fast_) return e.decline("a sum wider than 62 bits");
    std::string s;
    for (auto& i : in_) s += (s.empty() ? "" : " + ") + e.raw(*i);
    e.write(sum, ovf_ == Overflow::saturate ? Emitter::saturate(s, w_.lo, w_.hi, w_.mask) : "(u64)(" + s + ")");
  }
  std::vector<std::unique_ptr<In>> in_;
  Overflow ovf_;
  detail::Word64 w_{sum.format()};
  bool fast_ = false; // the sum fits (w_.fits) and so does every partial sum
};

} // namespace hwsim::blocks
