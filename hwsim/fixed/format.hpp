// Fixed-point word formats and the vocabulary of the explicit quantisation
// and overflow rules every arithmetic block applies when it narrows a result
// (ac_fixed's). The compiled schedule's C++ includes this header's text (the
// ops use it, hwsim/fixed/requantize.hpp), so it needs only standard headers.
#pragma once

#include <cstdint>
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
  constexpr std::uint64_t mask() const { return width >= 64 ? ~std::uint64_t{0} : ((std::uint64_t{1} << width) - 1); }
  /// Smallest and largest raw integers the format holds.
  constexpr std::int64_t raw_min() const {
    return is_signed ? -(std::int64_t)((std::uint64_t{1} << (width - 1)) - 1) - 1 : 0;
  }
  constexpr i128 raw_max() const { return is_signed ? (i128)((std::uint64_t{1} << (width - 1)) - 1) : (i128)mask(); }
  /// Raw integer (sign-extended) held in `bits`.
  constexpr i128 raw(std::uint64_t bits) const {
    // Every block reads its operands through this: shifts, no 128-bit compare.
    if (width >= 64) return is_signed ? (i128)(std::int64_t)bits : (i128)bits;
    if (!is_signed) return (i128)(bits & mask());
    const int up = 64 - width;
    return (i128)((std::int64_t)(bits << up) >> up);
  }
  /// The same in 64 bits, for a word narrower than 64 bits or signed
  /// (`bits` masked to the width, as a signal's word is).
  // (One test, not two: a signed word of 64 bits shifts by 0. An op's
  // word read at run time, the interpreter's, pays one branch less.)
  constexpr std::int64_t raw64(std::uint64_t bits) const {
    if (!is_signed) return (std::int64_t)bits;
    const int up = 64 - width;
    return (std::int64_t)(bits << up) >> up;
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

/// Converts a double into `to` (through requantize(), exactly). Non-finite
/// input throws std::invalid_argument; a value outside the format throws
/// std::out_of_range unless `o` is wrap or saturate.
Quantised from_double(double value, Format to, Quant q = Quant::round_half_even, Overflow o = Overflow::error);

/// Sign-extends/zero-extends `bits` of `f` to the raw integer. Shorthand.
inline i128 raw_of(std::uint64_t bits, Format f) { return f.raw(bits); }

} // namespace hwsim
