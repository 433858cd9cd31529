// Requantisation — narrowing `raw · 2^−from_frac` into a format with a
// quantisation and an overflow rule — defined twice and nowhere else: once
// exactly in 128 bits (requantize128, any formats, |raw| < 2^120), once in
// 64 bits with its constants worked out when a block is built
// (Requantizer, where the values leave room). Every rounding and every
// saturation of the simulator is one of these two: the blocks' ops call
// them, the compiled schedule's C++ includes this header's text, and
// tests/hwsim/format_test.cpp checks both against an exact model,
// exhaustively for small words.
#pragma once

#include "hwsim/fixed/format.hpp"

#include <cstdint>

namespace hwsim {

/// The 128-bit definition, for every case: `raw` within ±2^120 (every
/// product of two 60-bit words), any shift, any target. A value that does
/// not fit wraps or saturates as `o` says and sets `overflow`; with
/// Overflow::error it wraps (requantize() makes that an error).
constexpr Quantised requantize128(i128 raw, int from_frac, Format to, Quant q, Overflow o) {
  const int s = from_frac - to.frac;
  i128 v = raw;
  if (s >= 126) {
    // |raw| < 2^120: the quotient is 0 or −1 and no tie is possible.
    v = (q == Quant::truncate && raw < 0) ? -1 : 0;
  } else if (s > 0) {
    const i128 floor_q = raw >> s; // arithmetic shift: floor division (C++20)
    const i128 rem = raw - (floor_q << s);
    const i128 half = (i128)1 << (s - 1);
    v = floor_q;
    if (q == Quant::round_half_up     ? rem >= half
        : q == Quant::round_half_even ? rem > half || (rem == half && (floor_q & 1))
                                      : false)
      ++v;
  } else if (s < 0) {
    // Widening the fraction: exact unless the value leaves 126 bits.
    const int k = -s;
    const i128 lim = (i128)1 << (126 - (k > 126 ? 126 : k));
    if (raw != 0 && (k >= 126 || raw >= lim || raw <= -lim)) {
      // |value| >= 2^126: out of range. Keep its low 64 bits (for wrap) under
      // an offset of ±2^100 that puts it beyond every format (for saturate).
      const std::uint64_t low = k >= 64 ? 0 : (std::uint64_t)raw << k;
      v = (i128)low + (raw > 0 ? (i128)1 << 100 : -((i128)1 << 100));
    } else {
      v = raw == 0 ? 0 : raw * ((i128)1 << k); // raw == 0 may come with k >= 128
    }
  }
  Quantised r;
  const i128 lo = to.raw_min(), hi = to.raw_max();
  if (v < lo || v > hi) {
    r.overflow = true;
    if (o == Overflow::saturate) v = v < lo ? lo : hi;
  }
  r.bits = to.bits_of(v);
  return r;
}

/// requantize128 with Overflow::error an error: throws std::out_of_range
/// naming the value and the format (hwsim/fixed/format.cpp).
Quantised requantize(i128 raw, int from_frac, Format to, Quant q, Overflow o);

/// The 64-bit definition, for formats fixed when a block is built: the
/// shift, the rounding bias and the limits worked out once.
/// `magnitude_bits` bounds the values the block will pass (|raw| <
/// 2^bits); where fast() holds, operator() gives requantize128's bits for
/// every such value, and a block where it does not calls general().
class Requantizer {
public:
  constexpr Requantizer() = default;
  constexpr Requantizer(int from_frac, Format to, Quant q, Overflow o, int magnitude_bits)
      : from_frac_(from_frac), to_(to), q_(q), o_(o) {
    const int s = from_frac - to.frac;
    left_ = s < 0 ? -s : 0;
    right_ = s > 0 ? s : 0;
    // |v · 2^left| < 2^61 and the bias < 2^61: the sum stays inside int64.
    fast_ = o != Overflow::error && to.width < 64 && right_ <= 61 && magnitude_bits + left_ <= 61;
    if (!fast_) return;
    const std::int64_t half = right_ > 0 ? std::int64_t{1} << (right_ - 1) : 0;
    bias_ = q == Quant::truncate ? 0 : q == Quant::round_half_up ? half : (half > 0 ? half - 1 : 0);
    odd_ = q == Quant::round_half_even && right_ > 0 ? 1 : 0;
    saturate_ = o == Overflow::saturate;
    lo_ = to.raw_min();
    hi_ = static_cast<std::int64_t>(to.raw_max());
    mask_ = to.mask();
  }
  constexpr bool fast() const { return fast_; }
  /// The stored bits of `v · 2^−from_frac` in `to` (fast() must hold).
  constexpr std::uint64_t operator()(std::int64_t v) const {
    const auto x = static_cast<std::int64_t>(static_cast<std::uint64_t>(v) << left_);
    // Round half to even: add half − 1, plus 1 when the kept part is odd.
    std::int64_t r = (x + bias_ + ((x >> right_) & odd_)) >> right_;
    // Saturation as a branch on one range test (r − lo above hi − lo,
    // unsigned), taken rarely: written as the clamp r < lo ? lo : r > hi ?
    // hi : r, GCC makes it two conditional moves, whose latency every word
    // after it waits on (fig3_6's Sm1 → MUL1 → Sm2 chain: 0.95× compiled).
    if (saturate_ && static_cast<std::uint64_t>(r) - static_cast<std::uint64_t>(lo_) >
                         static_cast<std::uint64_t>(hi_) - static_cast<std::uint64_t>(lo_)) [[unlikely]]
      r = r < lo_ ? lo_ : hi_;
    return static_cast<std::uint64_t>(r) & mask_;
  }
  /// The same for any value, through the 128-bit definition. (Never
  /// inlined: the interpreter's call processes inline their op whole, and
  /// this rare path, copied into each, made them several times the size of
  /// their usual path, more than the instruction cache holds for a netlist.)
  [[gnu::noinline]] constexpr std::uint64_t general(i128 v) const {
    return requantize128(v, from_frac_, to_, q_, o_).bits;
  }

private:
  int from_frac_ = 0;
  Format to_{};
  Quant q_ = Quant::truncate;
  Overflow o_ = Overflow::wrap;
  bool fast_ = false;
  bool saturate_ = false;
  int left_ = 0, right_ = 0;
  std::int64_t bias_ = 0, odd_ = 0, lo_ = 0, hi_ = 0;
  std::uint64_t mask_ = 0;
};

} // namespace hwsim
