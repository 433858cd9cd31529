// Cmp in Fig. 3.3: a bank of magnitude comparators of x against boundary
// constants fixed by wiring, priority-encoded into the number of the interval
// that holds |x|; the sign of x is the code's top bit, so the code can address
// a coefficient PROM directly. code = neg·2^k + #{boundaries ≤ |x|}.
#pragma once

#include "blocks/primitives/op_sources.hpp"
#include "blocks/primitives/ops/interval_comparator.hpp"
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
        bounds_(std::move(boundaries)), op_{f, bounds_} {
    for (std::size_t i = 1; i < bounds_.size(); ++i)
      if (bounds_[i] <= bounds_[i - 1]) throw std::invalid_argument("interval boundaries must ascend");
    cell(op_, op_sources());
    combinational<&ops::IntervalComparator::eval>("eval", {x}, {code, neg});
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
  std::vector<i128> bounds_;
  ops::IntervalComparator op_; // (its bounds are bounds_)
};

} // namespace hwsim::blocks
