// Sm in the thesis figures: a W-bit adder / subtractor. Subtraction is the
// hardware's: b inverted (sub = 1) plus a carry-in of 1 (cin = 1), so a
// subtractor is an adder with both held at 1. Inputs are sign- or
// zero-extended to the sum's width; all three words share one binary point.
#pragma once

#include "hwsim/core/module.hpp"

#include <stdexcept>

namespace hwsim::blocks {

namespace detail {
// W-bit addition a + (b ^ inv) + cin on extended operands; returns the W-bit
// sum and the carry out of bit W−1.
struct AddResult {
  std::uint64_t sum;
  bool carry;
  bool overflow; // signed overflow (two's complement)
};
inline AddResult add_bits(std::uint64_t a, std::uint64_t b, bool invert_b, bool cin, int width) {
  const std::uint64_t mask = width >= 64 ? ~0ull : ((1ull << width) - 1);
  a &= mask;
  b = (invert_b ? ~b : b) & mask;
  const u128 full = (u128)a + b + (cin ? 1 : 0);
  const std::uint64_t sum = (std::uint64_t)full & mask;
  const bool carry = (full >> width) & 1;
  const std::uint64_t sign = 1ull << (width - 1);
  const bool overflow = (~(a ^ b) & (a ^ sum) & sign) != 0;
  return {sum, carry, overflow};
}
/// An adder's result word in 64-bit arithmetic: whether it leaves room (no
/// wider than 62 bits, so extended operands and exact sums fit), its mask and
/// its range. The fast paths of the adders and accumulators.
struct Word64 {
  explicit Word64(const Format& f)
      : fits(f.width <= 62), mask(f.mask()), lo(f.raw_min()), hi(static_cast<std::int64_t>(f.raw_max())) {}
  /// The bits of `v` clamped to the range.
  std::uint64_t saturate(std::int64_t v) const { return static_cast<std::uint64_t>(v < lo ? lo : v > hi ? hi : v) & mask; }
  bool fits;
  std::uint64_t mask;
  std::int64_t lo, hi;
};
inline void require_aligned(const Format& in, const Format& out, const char* what) {
  if (in.frac != out.frac || in.width > out.width)
    throw std::invalid_argument(std::string(what) + " must share the sum's binary point and be no wider");
}
} // namespace detail

class Adder final : public Module {
public:
  Adder(Module& parent, std::string name, Format fa, Format fb, Format fsum,
        Overflow ovf = Overflow::wrap)
      : Module(parent, std::move(name)), a(*this, "a", fa), b(*this, "b", fb),
        cin(*this, "cin", Format::bit()), sub(*this, "sub", Format::bit()),
        sum(*this, "sum", fsum), co(*this, "co", Format::bit()), sign(*this, "sign", Format::bit()),
        ovf_(ovf) {
    detail::require_aligned(fa, fsum, "adder input a");
    detail::require_aligned(fb, fsum, "adder input b");
    if (ovf == Overflow::error) throw std::invalid_argument("an adder wraps or saturates");
    process<&Adder::eval>(this, "eval")
        .sensitive(a).sensitive(b).sensitive(cin).sensitive(sub)
        .drives(sum).drives(co).drives(sign).emits<&Adder::emit_eval>();
  }
  Adder(Module& parent, std::string name, Format f, Overflow ovf = Overflow::wrap)
      : Adder(parent, std::move(name), f, f, f, ovf) {}

  In a;        // augend
  In b;        // addend (inverted when sub = 1)
  In cin;      // carry in (1 with sub = 1 makes a − b)
  In sub;      // subtract mode: invert b
  Signal sum;  // a ± b, wrapped or saturated to the sum's format
  Signal co;   // carry out of the top bit
  Signal sign; // top bit of sum

private:
  void eval() {
    const Format& fs = sum.format();
    std::uint64_t s;
    bool carry;
    if (w_.fits) {
      // A sum no wider than 62 bits: the extended operands, their sum and the
      // exact value all fit 64 bits.
      const bool inv = sub.bit(), c = cin.bit();
      const std::int64_t ra = a.raw64(), rb = b.raw64();
      const std::uint64_t ea = static_cast<std::uint64_t>(ra) & w_.mask;
      const std::uint64_t eb = (inv ? ~static_cast<std::uint64_t>(rb) : static_cast<std::uint64_t>(rb)) & w_.mask;
      const std::uint64_t full = ea + eb + c;
      s = full & w_.mask;
      carry = (full >> fs.width) & 1;
      if (ovf_ == Overflow::saturate) s = w_.saturate(ra + (inv ? -rb - 1 : rb) + c);
    } else {
      const std::uint64_t ea = fs.bits_of(a.raw()), eb = fs.bits_of(b.raw());
      auto r = detail::add_bits(ea, eb, sub.bit(), cin.bit(), fs.width);
      s = r.sum;
      carry = r.carry;
      if (ovf_ == Overflow::saturate) {
        // Exact result from the extended operands, clamped to the range.
        const i128 exact = a.raw() + (sub.bit() ? -b.raw() - 1 : b.raw()) + (cin.bit() ? 1 : 0);
        s = requantize(exact, fs.frac, fs, Quant::truncate, Overflow::saturate).bits;
      }
    }
    sum.write(s);
    co.write(carry);
    sign.write((s >> (fs.width - 1)) & 1);
  }
  void emit_eval(Emitter& e) const {
    if (!w_.fits) return e.decline("a sum wider than 62 bits");
    const int width = sum.format().width;
    const std::string inv = e.local(), c = e.local(), ra = e.local(), rb = e.local(), full = e.local(), s = e.local();
    const std::string m = Emitter::u64(w_.mask);
    e.line(fmt::format("const u64 {} = {}, {} = {};", inv, e.bit(sub), c, e.bit(cin)));
    e.line(fmt::format("const i64 {} = {}, {} = {};", ra, e.raw(a), rb, e.raw(b)));
    e.line(fmt::format("const u64 {} = ((u64){} & {}) + (({} ? ~(u64){} : (u64){}) & {}) + {};", full, ra, m, inv, rb,
                       rb, m, c));
    e.line(fmt::format("const u64 {} = {};", s,
                       ovf_ == Overflow::saturate
                           ? Emitter::saturate(fmt::format("{} + ({} ? -{} - 1 : {}) + (i64){}", ra, inv, rb, rb, c),
                                               w_.lo, w_.hi, w_.mask)
                           : fmt::format("{} & {}", full, m)));
    e.write(sum, s);
    e.write(co, fmt::format("({} >> {}) & 1", full, width));
    e.write(sign, fmt::format("({} >> {}) & 1", s, width - 1));
  }
  Overflow ovf_;
  detail::Word64 w_{sum.format()};
};

} // namespace hwsim::blocks
