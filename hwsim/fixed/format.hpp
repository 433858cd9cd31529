// Fixed-point word formats and the explicit quantisation / overflow rules that
// every arithmetic block applies when it narrows a result (ac_fixed vocabulary).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace hwsim {

// 128-bit intermediates for exact products and sums (a GCC/Clang extension).
__extension__ typedef __int128 i128;
__extension__ typedef unsigned __int128 u128;

/// Quantisation applied when fraction bits are dropped.
enum class Quant : std::uint8_t {
  truncate,        ///< toward −∞ (drop the bits; AC_TRN)
  round_half_up,   ///< to nearest, ties toward +∞ (AC_RND)
  round_half_even, ///< to nearest, ties to even (AC_RND_CONV)
};

/// Overflow handling when integer bits are dropped.
enum class Overflow : std::uint8_t {
  wrap,     ///< keep the low bits (AC_WRAP)
  saturate, ///< clamp to the format's range (AC_SAT)
  error,    ///< a value that does not fit is an error (used for inputs)
};

/// A word format: `width` bits of which `frac` are to the right of the
/// binary point; value = raw · 2^−frac. `frac` may exceed `width` or be
/// negative. Signed words are two's complement.
struct Format {
  int width = 1;
  int frac = 0;
  bool is_signed = false;

  constexpr Format() = default;
  constexpr Format(int w, int f, bool s) : width(w), frac(f), is_signed(s) {}

  static constexpr Format bit() { return {1, 0, false}; }
  static constexpr Format s(int w, int f) { return {w, f, true}; }
  static constexpr Format u(int w, int f) { return {w, f, false}; }

  constexpr int int_bits() const { return width - frac; }
  constexpr std::uint64_t mask() const {
    return width >= 64 ? ~std::uint64_t{0} : ((std::uint64_t{1} << width) - 1);
  }
  /// Smallest and largest raw integers the format holds.
  constexpr std::int64_t raw_min() const {
    return is_signed ? -(std::int64_t)((std::uint64_t{1} << (width - 1)) - 1) - 1 : 0;
  }
  constexpr i128 raw_max() const {
    return is_signed ? (i128)((std::uint64_t{1} << (width - 1)) - 1) : (i128)mask();
  }
  /// Raw integer (sign-extended) held in `bits`.
  constexpr i128 raw(std::uint64_t bits) const {
    // Every block reads its operands through this: shifts, no 128-bit compare.
    if (width >= 64) return is_signed ? (i128)(std::int64_t)bits : (i128)bits;
    if (!is_signed) return (i128)(bits & mask());
    const int up = 64 - width;
    return (i128)((std::int64_t)(bits << up) >> up);
  }
  constexpr std::uint64_t bits_of(i128 raw) const { return (std::uint64_t)raw & mask(); }
  double lsb() const;
  double to_double(std::uint64_t bits) const;
  long double to_long_double(std::uint64_t bits) const;
  double min_value() const;
  double max_value() const;
  /// "s1.15" style: sign, integer bits, '.', fraction bits ("u0.8", "s18.-2").
  std::string str() const;
  /// Throws std::invalid_argument if the width is outside 1–64.
  void validate() const;

  friend constexpr bool operator==(const Format&, const Format&) = default;
};

/// Parses "s1.15" / "u0.8" (as Format::str writes them).
Format parse_format(const std::string& text);

/// The result of narrowing a value into a format.
struct Quantised {
  std::uint64_t bits = 0; ///< stored word, masked to the format's width
  bool overflow = false;  ///< the value did not fit (before wrap/saturate)
};

namespace detail {
/// requantize() for every case (the inline fast path's fallback).
Quantised requantize_general(i128 raw, int from_frac, Format to, Quant q, Overflow o);
} // namespace detail

/// Narrows raw value `raw · 2^−from_frac` into `to` with the given rules.
/// `raw` must stay within ±2^120 (every product of two 60-bit words does).
/// With Overflow::error an out-of-range value throws std::out_of_range.
inline Quantised requantize(i128 raw, int from_frac, Format to, Quant q, Overflow o) {
  // The blocks' common case inline, in 64-bit arithmetic: dropping 0…62
  // fraction bits of a value that fits 64 bits, into a format narrower than
  // 64 bits, wrapping or saturating. The same rules as the general path
  // (tests/hwsim/format_test.cpp checks both against an exact model, exhaustively
  // for small words).
  const int s = from_frac - to.frac;
  const auto v = static_cast<std::int64_t>(raw);
  if (s < 0 || s > 62 || to.width >= 64 || static_cast<i128>(v) != raw || o == Overflow::error)
    return detail::requantize_general(raw, from_frac, to, q, o);
  std::int64_t r = v >> s; // arithmetic: floor
  if (s > 0 && q != Quant::truncate) {
    const std::uint64_t rem = static_cast<std::uint64_t>(v) & ((std::uint64_t{1} << s) - 1);
    const std::uint64_t half = std::uint64_t{1} << (s - 1);
    if (q == Quant::round_half_up ? rem >= half : rem > half || (rem == half && (r & 1))) ++r;
  }
  Quantised out;
  const std::int64_t lo = to.raw_min(), hi = static_cast<std::int64_t>(to.raw_max());
  if (r < lo || r > hi) {
    out.overflow = true;
    if (o == Overflow::saturate) r = r < lo ? lo : hi;
  }
  out.bits = static_cast<std::uint64_t>(r) & to.mask();
  return out;
}

/// requantize() for formats fixed when a block is built: the shift, the
/// rounding bias and the limits worked out once, the arithmetic in 64 bits.
/// `magnitude_bits` bounds the values the block will pass (|raw| < 2^bits);
/// where fast() holds, operator() gives requantize()'s bits for every such
/// value (tests/hwsim/format_test.cpp checks it exhaustively for small words), and
/// a block where it does not calls general().
class Requantizer {
public:
  Requantizer() = default;
  Requantizer(int from_frac, Format to, Quant q, Overflow o, int magnitude_bits)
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
  bool fast() const { return fast_; }
  /// The stored bits of `v · 2^−from_frac` in `to` (fast() must hold).
  std::uint64_t operator()(std::int64_t v) const {
    const auto x = static_cast<std::int64_t>(static_cast<std::uint64_t>(v) << left_);
    // Round half to even: add half − 1, plus 1 when the kept part is odd.
    std::int64_t r = (x + bias_ + ((x >> right_) & odd_)) >> right_;
    if (saturate_) r = r < lo_ ? lo_ : (r > hi_ ? hi_ : r);
    return static_cast<std::uint64_t>(r) & mask_;
  }
  /// The same for any value, through requantize().
  std::uint64_t general(i128 v) const { return requantize(v, from_frac_, to_, q_, o_).bits; }

private:
  friend class Emitter; // writes operator() with these constants (hwsim/compiled/emit.hpp)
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

/// Converts a double into `to`. Non-finite input throws std::invalid_argument;
/// a value outside the format throws std::out_of_range unless `o` is wrap or
/// saturate.
Quantised from_double(double value, Format to, Quant q = Quant::round_half_even,
                      Overflow o = Overflow::error);

/// Sign-extends/zero-extends `bits` of `f` to the raw integer. Shorthand.
inline i128 raw_of(std::uint64_t bits, Format f) { return f.raw(bits); }

} // namespace hwsim
