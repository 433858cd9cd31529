// The tests' reference arithmetic on whole numbers, written independently of
// hwsim's fixed point (hwsim/fixed/): the rounding a datapath should do,
// derived from its definition, to compare the hardware's words against.
#pragma once

#include <cmath>

namespace hwsim::testing {

/// v·2^frac rounded to the nearest integer, ties to even: std::nearbyint in
/// the default rounding mode (round to nearest even); the scaling is exact.
inline long long quantise(double v, int frac) { return static_cast<long long>(std::nearbyint(std::ldexp(v, frac))); }
/// ⌊n/d⌋ for d > 0 and any sign of n.
inline long long floor_div(long long n, long long d) {
  long long q = n / d;
  if (n % d != 0 && n < 0) --q;
  return q;
}
/// ⌈n/d⌉ for d > 0.
inline long long ceil_div(long long n, long long d) { return -floor_div(-n, d); }
/// n/d rounded to nearest, ties to even (d > 0).
inline long long round_half_even(long long n, long long d) {
  const long long q = floor_div(n, d), r2 = 2 * (n - q * d);
  if (r2 > d) return q + 1;
  if (r2 == d) return q % 2 != 0 ? q + 1 : q;
  return q;
}

} // namespace hwsim::testing
