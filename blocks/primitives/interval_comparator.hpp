// Cmp in Fig. 3.3: a bank of magnitude comparators of x against boundary
// constants fixed by wiring, priority-encoded into the number of the interval
// that holds |x|; the sign of x is the code's top bit, so the code can address
// a coefficient PROM directly. code = neg·2^k + #{boundaries ≤ |x|}.
#pragma once

#include "hwsim/core/module.hpp"

#include <stdexcept>
#include <vector>

namespace hwsim::blocks {

class IntervalComparator final : public Module {
public:
  /// `boundaries` ascending, as raw words of `f` (all positive).
  IntervalComparator(Module& parent, std::string name, Format f, std::vector<i128> boundaries)
      : Module(parent, std::move(name)), x(*this, "x", f),
        code(*this, "code", Format::u(index_bits(boundaries.size()) + 1, 0)), neg(*this, "neg", Format::bit()),
        bounds_(std::move(boundaries)) {
    for (std::size_t i = 1; i < bounds_.size(); ++i)
      if (bounds_[i] <= bounds_[i - 1]) throw std::invalid_argument("interval boundaries must ascend");
    process<&IntervalComparator::eval>(this, "eval").sensitive(x).drives(code).drives(neg)
        .emits<&IntervalComparator::emit_eval>();
  }
  static int index_bits(std::size_t boundaries) {
    int w = 1;
    while ((std::size_t{1} << w) < boundaries + 1) ++w;
    return w;
  }
  std::size_t comparators() const { return bounds_.size(); }

  In x;        // the word to classify
  Signal code; // {neg, interval number}
  Signal neg;  // x < 0

private:
  void eval() {
    const i128 v = x.raw();
    const bool n = v < 0;
    const i128 mag = n ? -v : v;
    std::uint64_t idx = 0;
    for (i128 b : bounds_) idx += mag >= b;
    const int k = code.format().width - 1;
    code.write((std::uint64_t{n} << k) | idx);
    neg.write(n);
  }
  void emit_eval(Emitter& e) const {
    // |x| of a word narrower than 63 bits and every bound in 64 bits.
    if (x.format().width > 62) return e.decline("a word wider than 62 bits");
    for (i128 b : bounds_)
      if (b > ((i128)1 << 62)) return e.decline("a boundary wider than 62 bits");
    const std::string v = e.local(), mag = e.local();
    e.line(fmt::format("const i64 {} = {};", v, e.raw(x)));
    e.line(fmt::format("const i64 {} = {} < 0 ? -{} : {};", mag, v, v, v));
    std::string idx;
    for (i128 b : bounds_) idx += fmt::format(" + (u64)({} >= {})", mag, Emitter::i64(static_cast<std::int64_t>(b)));
    const int k = code.format().width - 1;
    e.write(code, fmt::format("((u64)({} < 0) << {}) | (0{})", v, k, idx));
    e.write(neg, fmt::format("{} < 0", v));
  }
  std::vector<i128> bounds_;
};

} // namespace hwsim::blocks
