// Cmp / CMP in the thesis figures: compares two words of one format
// (two's-complement order when signed). Combinational.
#pragma once

#include "hwsim/core/module.hpp"

namespace hwsim::blocks {

class Comparator final : public Module {
public:
  Comparator(Module& parent, std::string name, Format f)
      : Module(parent, std::move(name)), a(*this, "a", f), b(*this, "b", f),
        lt(*this, "lt", Format::bit()), eq(*this, "eq", Format::bit()), gt(*this, "gt", Format::bit()) {
    process<&Comparator::eval>(this, "eval").sensitive(a).sensitive(b).drives(lt).drives(eq).drives(gt)
        .emits<&Comparator::emit_eval>();
  }

  In a;      // left operand
  In b;      // right operand
  Signal lt; // a < b
  Signal eq; // a = b
  Signal gt; // a > b

private:
  void eval() {
    if (fast_) {
      const std::int64_t x = a.raw64(), y = b.raw64();
      lt.write(x < y);
      eq.write(x == y);
      gt.write(x > y);
      return;
    }
    const i128 x = a.raw(), y = b.raw();
    lt.write(x < y);
    eq.write(x == y);
    gt.write(x > y);
  }
  void emit_eval(Emitter& e) const {
    if (!fast_) return e.decline("operands wider than 64 bits");
    const std::string x = e.local(), y = e.local();
    e.line(fmt::format("const i64 {} = {}, {} = {};", x, e.raw(a), y, e.raw(b)));
    e.write(lt, fmt::format("{} < {}", x, y));
    e.write(eq, fmt::format("{} == {}", x, y));
    e.write(gt, fmt::format("{} > {}", x, y));
  }
  // Words that fit int64: narrower than 64 bits, or signed.
  bool fast_ = a.expected().width < 64 || a.expected().is_signed;
};

} // namespace hwsim::blocks
