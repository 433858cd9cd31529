// Sm with more than two operands (Fig. 2.4 sums three products in one Sm): a
// multi-operand adder on a common binary point, wrapping or saturating.
#pragma once

#include "blocks/adder.hpp"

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
    p.drives(sum);
    int log_n = 0;
    while ((1u << log_n) < operands) ++log_n;
    fast_ = fsum.width <= 62 && fin.width + log_n <= 62;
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
      if (ovf_ == Overflow::saturate) s = s < lo_ ? lo_ : (s > hi_ ? hi_ : s);
      sum.write(static_cast<std::uint64_t>(s) & mask_);
      return;
    }
    i128 s = 0;
    for (auto& i : in_) s += i->raw();
    const Format& f = sum.format();
    sum.write(ovf_ == Overflow::saturate ? requantize(s, f.frac, f, Quant::truncate, Overflow::saturate).bits
                                         : f.bits_of(s));
  }
  std::vector<std::unique_ptr<In>> in_;
  Overflow ovf_;
  bool fast_ = false;
  std::uint64_t mask_ = sum.format().mask();
  std::int64_t lo_ = sum.format().raw_min(), hi_ = static_cast<std::int64_t>(sum.format().raw_max());
};

} // namespace hwsim::blocks
