// Exhaustive checks of the fixed-point word code (hwsim/fixed/format.hpp, format.cpp)
// against an independent model.
//
// The model (namespace `model` below) works on exact dyadic rationals m·2^e
// (m an i128, e an int). Rounding is done with integer division and an exact
// remainder compared against 1/2; wrapping is the mathematical residue modulo
// 2^width; saturation is a clamp to ranges built by repeated doubling. Doubles
// enter the model by decoding their IEEE-754 bit pattern, so nothing in the
// model calls requantize, from_double, Format::raw or the shifts format.cpp
// uses. The loops under test count their cases and report at most a dozen
// mismatches each, so a broken rule gives a readable failure, not millions.
#include "blocks/numerics/splitmix.hpp"
#include "hwsim/fixed/format.hpp"
#include "hwsim/fixed/requantize.hpp"

#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {

using hwsim::Format;
using hwsim::i128;
using hwsim::Overflow;
using hwsim::Quant;
using hwsim::Quantised;
using hwsim::Requantizer;

constexpr Quant kQuants[] = {Quant::truncate, Quant::round_half_up, Quant::round_half_even};

// The modes' names, for the failure messages.
template <class Mode> using Names = std::pair<Mode, const char*>[3];
constexpr Names<Quant> kQuantNames = {{Quant::truncate, "truncate"},
                                      {Quant::round_half_up, "round_half_up"},
                                      {Quant::round_half_even, "round_half_even"}};
constexpr Names<Overflow> kOverflowNames = {
    {Overflow::wrap, "wrap"}, {Overflow::saturate, "saturate"}, {Overflow::error, "error"}};

template <class Mode> const char* name_in(const Names<Mode>& names, Mode m) {
  for (const auto& [mode, text] : names)
    if (mode == m) return text;
  return "?";
}
const char* name(Quant q) { return name_in(kQuantNames, q); }
const char* name(Overflow o) { return name_in(kOverflowNames, o); }

std::string dec(i128 v) {
  if (v == 0) return "0";
  const bool neg = v < 0;
  std::string s;
  while (v != 0) { // works on the negative side too, so the minimum prints
    const int d = (int)(v % 10);
    s.insert(s.begin(), char('0' + (neg ? -d : d)));
    v /= 10;
  }
  return neg ? "-" + s : s;
}

std::string hex(std::uint64_t v) {
  static const char digits[] = "0123456789abcdef";
  std::string s;
  do {
    s.insert(s.begin(), digits[v % 16]);
    v /= 16;
  } while (v != 0);
  return "0x" + s;
}

// Labels formats without Format::str, which is itself under test.
std::string describe(Format f) {
  return std::string("{width ") + std::to_string(f.width) + ", frac " + std::to_string(f.frac) +
         (f.is_signed ? ", signed}" : ", unsigned}");
}

std::string describe(double d) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", d);
  return buf;
}

// ---------------------------------------------------------------------------
// The independent model.
namespace model {

/// 2^e for 0 <= e <= 126, by repeated doubling.
i128 pow2(int e) {
  i128 p = 1;
  for (int i = 0; i < e; ++i) p *= 2;
  return p;
}

/// Number of binary digits of |v| (|v| < 2^127).
int bit_length(i128 v) {
  if (v < 0) v = -v;
  int n = 0;
  while (v != 0) {
    v /= 2;
    ++n;
  }
  return n;
}

/// The exact value m·2^e.
struct Dyadic {
  i128 m = 0;
  int e = 0;
};

Dyadic normalise(Dyadic x) {
  if (x.m == 0) return {0, 0};
  while (x.m % 2 == 0) {
    x.m /= 2;
    ++x.e;
  }
  return x;
}

bool same_value(Dyadic a, Dyadic b) {
  a = normalise(a);
  b = normalise(b);
  return a.m == b.m && a.e == b.e;
}

/// floor(n / d) for d > 0 (C++ division truncates toward zero).
i128 floor_div(i128 n, i128 d) {
  i128 q = n / d;
  if (n % d != 0 && n < 0) q -= 1;
  return q;
}

/// v mod 2^w in [0, 2^w), 1 <= w <= 64.
i128 mod_pow2(i128 v, int w) {
  const i128 m = pow2(w);
  i128 r = v % m;
  if (r < 0) r += m;
  return r;
}

/// Rounds x to an integer with rule q. The result has e >= 0.
Dyadic round(Dyadic x, Quant q) {
  if (x.e >= 0 || x.m == 0) return x; // already an integer
  if (x.e < -125) {
    // The denominator does not fit an i128. Callers only get here with
    // 0 < |x| < 1/2; for such x every rule depends only on the sign of x
    // (floor is 0 or −1, the remainder is below or above 1/2), so ±2^−125
    // rounds identically.
    if (bit_length(x.m) + x.e >= -1) throw std::logic_error("model: |x| >= 1/2 with e < -125");
    x = {x.m > 0 ? 1 : -1, -125};
  }
  const i128 den = pow2(-x.e);
  const i128 fl = floor_div(x.m, den);
  const i128 rem = x.m - fl * den; // x − floor(x) = rem/den, 0 <= rem < den
  const i128 twice = 2 * rem;      // rem/den against 1/2: 2·rem against den
  i128 r = fl;
  switch (q) {
  case Quant::truncate: break;
  case Quant::round_half_up:
    if (twice >= den) r = fl + 1;
    break;
  case Quant::round_half_even:
    if (twice > den || (twice == den && fl % 2 != 0)) r = fl + 1;
    break;
  }
  return {r, 0};
}

i128 lowest(Format f) { return f.is_signed ? -pow2(f.width - 1) : 0; }
i128 highest(Format f) { return f.is_signed ? pow2(f.width - 1) - 1 : pow2(f.width) - 1; }

struct Result {
  std::uint64_t bits = 0;
  bool overflow = false;
};

/// Stores the integer n (n.e >= 0) in f: overflow flag, then wrap (residue
/// mod 2^width) or saturate (clamp). Overflow::error is judged by the flag.
Result fit(Dyadic n, Format f, Overflow o) {
  const i128 lo = lowest(f), hi = highest(f);
  Result r;
  if (n.m != 0 && bit_length(n.m) + n.e > 100) {
    // |n| >= 2^100: outside every format of at most 64 bits.
    r.overflow = true;
    if (o == Overflow::saturate) {
      r.bits = (std::uint64_t)mod_pow2(n.m > 0 ? hi : lo, f.width);
    } else {
      i128 b = mod_pow2(n.m, f.width);
      // times 2^e; after `width` doublings the residue is 0 for good
      for (int i = 0; i < n.e && i < f.width; ++i) b = mod_pow2(2 * b, f.width);
      r.bits = (std::uint64_t)b;
    }
    return r;
  }
  i128 v = n.m == 0 ? 0 : n.m * pow2(n.e); // |n| < 2^100 here
  if (v < lo || v > hi) {
    r.overflow = true;
    if (o == Overflow::saturate) v = v < lo ? lo : hi;
  }
  r.bits = (std::uint64_t)mod_pow2(v, f.width);
  return r;
}

/// The exact value of a finite double, from its bit pattern.
Dyadic of_double(double d) {
  const auto u = std::bit_cast<std::uint64_t>(d);
  const bool negative = (u >> 63) != 0;
  const int biased = (int)((u >> 52) & 0x7ff);
  const std::uint64_t fraction = u & ((std::uint64_t{1} << 52) - 1);
  if (biased == 0x7ff) throw std::logic_error("model: not a finite double");
  Dyadic x;
  if (biased == 0) {
    x = {(i128)fraction, -1074}; // subnormal
  } else {
    x = {(i128)(fraction + (std::uint64_t{1} << 52)), biased - 1075};
  }
  if (negative) x.m = -x.m;
  return normalise(x);
}

/// The raw integer a two's-complement / unsigned word holds.
i128 raw(std::uint64_t bits, Format f) {
  i128 v = mod_pow2((i128)bits, f.width);
  if (f.is_signed && v >= pow2(f.width - 1)) v -= pow2(f.width);
  return v;
}

Result requantize(i128 raw, int from_frac, Format to, Quant q, Overflow o) {
  // The value in units of the target LSB is raw · 2^(to.frac − from_frac).
  return fit(round(Dyadic{raw, to.frac - from_frac}, q), to, o);
}

Result from_double(double value, Format to, Quant q, Overflow o) {
  Dyadic x = of_double(value);
  x.e += to.frac;
  return fit(round(x, q), to, o);
}

} // namespace model

// ---------------------------------------------------------------------------
// Harness.

struct Tally {
  long long cases = 0;
  int failures = 0;
  void fail(const std::string& what) {
    if (++failures <= 12) FAIL_CHECK(what);
  }
};

std::string shown(const Quantised& r) { return hex(r.bits) + (r.overflow ? " (overflow)" : ""); }
std::string shown(const model::Result& r) { return hex(r.bits) + (r.overflow ? " (overflow)" : ""); }

/// Checks `call(o)` against `want(o)` for wrap and saturate, and that
/// Overflow::error throws std::out_of_range exactly when the model overflows
/// (and otherwise returns the in-range value). Three cases.
template <class Call, class Want, class Label> void check_overflow_modes(Tally& t, Call call, Want want, Label label) {
  for (Overflow o : {Overflow::wrap, Overflow::saturate}) {
    ++t.cases;
    const model::Result w = want(o);
    const Quantised g = call(o);
    if (g.bits != w.bits || g.overflow != w.overflow)
      t.fail(label() + ", " + name(o) + ": got " + shown(g) + ", model " + shown(w));
  }
  ++t.cases;
  const model::Result w = want(Overflow::wrap);
  try {
    const Quantised g = call(Overflow::error);
    if (w.overflow) t.fail(label() + ", error: returned " + shown(g) + " instead of throwing std::out_of_range");
    else if (g.bits != w.bits || g.overflow) t.fail(label() + ", error: got " + shown(g) + ", model " + shown(w));
  } catch (const std::out_of_range& e) {
    if (!w.overflow) t.fail(label() + ", error: threw '" + e.what() + "' but the value fits");
  }
}

/// hwsim::requantize(raw, from_frac, to, q, ·) against the model; a
/// failure names the source as `source` = `value` (from_frac, or the shift).
void check_requantize(Tally& t, i128 raw, int from_frac, const Format& to, Quant q, const char* source, int value) {
  check_overflow_modes(
      t, [&](Overflow o) { return hwsim::requantize(raw, from_frac, to, q, o); },
      [&](Overflow o) { return model::requantize(raw, from_frac, to, q, o); },
      [&] {
        return "requantize(raw " + dec(raw) + ", " + source + " " + std::to_string(value) + ") into " + describe(to) +
               ", " + name(q);
      });
}

/// hwsim::from_double(v, to, q, ·) against the model.
void check_from_double(Tally& t, double v, const Format& to, Quant q) {
  check_overflow_modes(
      t, [&](Overflow o) { return hwsim::from_double(v, to, q, o); },
      [&](Overflow o) { return model::from_double(v, to, q, o); },
      [&] { return "from_double(" + describe(v) + ") into " + describe(to) + ", " + name(q); });
}

/// Deterministic pseudo-random numbers.
struct Random : hwsim::numerics::SplitMix64 {
  using SplitMix64::SplitMix64;
  int between(int lo, int hi) { return lo + (int)(next() % (std::uint64_t)(hi - lo + 1)); }
};

std::vector<Format> small_formats(int max_width, std::initializer_list<int> fracs) {
  std::vector<Format> out;
  for (int w = 1; w <= max_width; ++w)
    for (int f : fracs)
      for (bool s : {false, true}) out.emplace_back(w, f, s);
  return out;
}

/// Finite doubles around every representable point and every rounding tie of
/// `f`, a few LSBs beyond its range: the point, the tie, and the doubles
/// immediately either side of each.
std::vector<double> doubles_around(Format f) {
  std::vector<double> out;
  const long long lo = (long long)model::lowest(f) - 3, hi = (long long)model::highest(f) + 3;
  for (long long j = lo; j <= hi; ++j) {
    const double point = std::ldexp((double)j, -f.frac);
    const double tie = std::ldexp((double)(2 * j + 1), -(f.frac + 1));
    for (double v : {point, tie}) {
      out.push_back(v);
      out.push_back(std::nextafter(v, -INFINITY));
      out.push_back(std::nextafter(v, INFINITY));
    }
  }
  return out;
}

} // namespace

// ---------------------------------------------------------------------------

TEST_CASE("requantize matches exact rounding and overflow for every raw value of every 1–8 bit "
          "source into every 1–6 bit target") {
  const std::vector<Format> targets = small_formats(6, {-1, 0, 1, 2, 4});
  Tally t;
  long long sources = 0;
  for (int sw = 1; sw <= 8; ++sw)
    for (bool ss : {false, true})
      for (int sf : {0, 1, 3, 6}) {
        const Format src{sw, sf, ss};
        for (i128 raw = model::lowest(src); raw <= model::highest(src); ++raw) {
          ++sources;
          for (const Format& to : targets)
            for (Quant q : kQuants) check_requantize(t, raw, sf, to, q, "from_frac", sf);
        }
      }
  CHECK(sources == 4LL * 2 * 510); // 4 fracs × 2 signednesses × Σ_{w=1..8} 2^w
  CHECK(t.cases == sources * 60 * 3 * 3);
  CHECK(t.failures == 0);
}

TEST_CASE("requantize matches the model for random raw values up to 2^120, extreme shifts and "
          "targets up to 64 bits") {
  Random rng{0x5eed'f00d};
  const int widths[] = {1, 2, 7, 31, 32, 33, 53, 63, 64};
  Tally t;
  for (int n = 0; n < 20000; ++n) {
    // |raw| < 2^120 (the documented limit), magnitude spread over all sizes.
    const int bits = rng.between(0, 120);
    i128 raw = (i128)(rng.next() >> 8) * model::pow2(64) + (i128)rng.next(); // 120 random bits
    raw %= model::pow2(bits);                                                // 0 <= raw < 2^bits
    if (rng.next() & 1) raw = -raw;
    const Format to{widths[rng.next() % 9], rng.between(-64, 127), (rng.next() & 1) != 0};
    // Shifts s = from_frac − to.frac from −140 to +140, and some far beyond.
    int from_frac = to.frac + rng.between(-140, 140);
    if (n % 50 == 0) from_frac = to.frac + (rng.next() & 1 ? 300 : -300);
    for (Quant q : kQuants) check_requantize(t, raw, from_frac, to, q, "from_frac", from_frac);
  }
  // Shifts right at the edges of the 128-bit intermediate.
  for (int s :
       {-130, -127, -126, -125, -124, -64, -63, -62, 62, 63, 64, 65, 119, 120, 121, 124, 125, 126, 127, 128, 129, 1000})
    for (i128 raw : {(i128)1, (i128)-1, (i128)3, (i128)-3, model::pow2(119), -model::pow2(119), model::pow2(120) - 1,
                     -(model::pow2(120) - 1), model::pow2(116) + 1, -(model::pow2(116) + 1)})
      for (const Format& to : {Format{64, 0, true}, Format{64, 0, false}, Format{64, 10, true}, Format{8, 27, true},
                               Format{5, -3, false}, Format{1, 0, false}})
        for (Quant q : kQuants) check_requantize(t, raw, to.frac + s, to, q, "shift", s);
  CHECK(t.cases == (20000LL + 22 * 10 * 6) * 3 * 3);
  CHECK(t.failures == 0);
}

// The blocks' precomputed requantizer against the same exact model, for the
// values its magnitude bound admits, wrap and saturate (error is never fast).
TEST_CASE("Requantizer gives the model's bits for every value within its bound, and says when it "
          "cannot") {
  Tally t;
  auto check = [&](i128 raw, int from_frac, Format to, Quant q, Overflow o, int mag) {
    const Requantizer rq(from_frac, to, q, o, mag);
    ++t.cases;
    const std::uint64_t want = model::requantize(raw, from_frac, to, q, o).bits;
    const std::uint64_t got = rq.fast() ? rq(static_cast<std::int64_t>(raw)) : rq.general(raw);
    if (got != want)
      t.fail("Requantizer(raw " + dec(raw) + ", from_frac " + std::to_string(from_frac) + ", magnitude " +
             std::to_string(mag) + ") into " + describe(to) + ", " + name(q) + ": " + std::to_string(got) +
             " != " + std::to_string(want));
  };
  // Every raw value of every 1–8 bit source into every 1–6 bit target.
  for (int sw = 1; sw <= 8; ++sw)
    for (bool ss : {false, true})
      for (int sf : {0, 1, 3, 6})
        for (i128 raw = model::lowest(Format{sw, sf, ss}); raw <= model::highest(Format{sw, sf, ss}); ++raw)
          for (const Format& to : small_formats(6, {-1, 0, 1, 2, 4}))
            for (Quant q : kQuants)
              for (Overflow o : {Overflow::wrap, Overflow::saturate}) check(raw, sf, to, q, o, sw);
  const long long small = t.cases;
  CHECK(small == 4LL * 2 * 510 * 60 * 3 * 2);
  // Wide words at the edges of the bound: |raw| up to 2^mag − 1 for mag up to
  // 61 (the fast path's limit with no left shift), left shifts up to the limit,
  // targets up to 63 bits and a 64-bit one (never fast).
  Random rng{0xfeed'5eed};
  for (int n = 0; n < 20000; ++n) {
    const int mag = rng.between(1, 70);
    i128 raw = (i128)(rng.next() >> 1);
    raw %= model::pow2(mag < 63 ? mag : 63);
    if (n % 7 == 0) raw = model::pow2(mag < 63 ? mag : 63) - 1; // the largest magnitude
    if (rng.next() & 1) raw = -raw;
    const int widths[] = {1, 8, 31, 32, 33, 53, 62, 63, 64};
    const Format to{widths[rng.next() % 9], rng.between(-8, 70), (rng.next() & 1) != 0};
    const int from_frac = to.frac + rng.between(-10, 64);
    for (Quant q : kQuants)
      for (Overflow o : {Overflow::wrap, Overflow::saturate}) check(raw, from_frac, to, q, o, mag);
  }
  CHECK(t.cases == small + 20000LL * 6);
  CHECK(t.failures == 0);
  // Where the path is 64-bit and where it is not.
  CHECK(Requantizer(30, Format::s(20, 16), Quant::round_half_even, Overflow::saturate, 40).fast());
  CHECK(Requantizer(0, Format::s(32, 0), Quant::truncate, Overflow::wrap, 61).fast());
  CHECK_FALSE(Requantizer(0, Format::s(32, 0), Quant::truncate, Overflow::wrap, 62).fast());
  CHECK_FALSE(Requantizer(0, Format::s(32, 3), Quant::truncate, Overflow::wrap, 59).fast()); // 59 + 3 > 61
  CHECK_FALSE(Requantizer(70, Format::s(8, 8), Quant::truncate, Overflow::wrap, 20).fast()); // shift 62
  CHECK_FALSE(Requantizer(0, Format::s(64, 0), Quant::truncate, Overflow::wrap, 20).fast());
  CHECK_FALSE(Requantizer(0, Format::s(8, 0), Quant::truncate, Overflow::error, 8).fast());
}

TEST_CASE("from_double matches exact rounding on a fine grid, at every tie and just either side of "
          "it, in every small format") {
  std::vector<double> common;
  for (int k = -300; k <= 300; ++k) common.push_back(k / 64.0);
  for (double v : {-0.0, std::numeric_limits<double>::denorm_min(), -std::numeric_limits<double>::denorm_min(),
                   std::numeric_limits<double>::min(), -std::numeric_limits<double>::min(), 1e-300, -1e-300, 0x1p62,
                   0x1p63, 0x1p64, -0x1p63, -0x1p64, 1e30, -1e30, 0x1p100 + 0x1p48, -(0x1p100 + 0x1p48),
                   0x1p101 + 0x1p49, std::numeric_limits<double>::max(), -std::numeric_limits<double>::max()})
    common.push_back(v);

  Tally t;
  long long values = 0;
  for (const Format& to : small_formats(6, {-2, -1, 0, 1, 2, 3, 6, 8})) {
    std::vector<double> all = doubles_around(to);
    all.insert(all.end(), common.begin(), common.end());
    for (double v : all) {
      ++values;
      for (Quant q : kQuants) check_from_double(t, v, to, q);
    }
  }
  CHECK(values > 96 * 601);
  CHECK(t.cases == values * 3 * 3);
  CHECK(t.failures == 0);
}

TEST_CASE("from_double matches the model for random doubles of every magnitude into formats up to "
          "64 bits") {
  Random rng{0xd0'0b1e};
  const int widths[] = {1, 3, 8, 16, 33, 52, 53, 54, 63, 64};
  const int fracs[] = {-64, -10, -1, 0, 1, 5, 31, 52, 64, 100, 127};
  Tally t;
  int n = 0;
  while (n < 20000) {
    double v;
    if (n % 2 == 0) {
      v = std::bit_cast<double>(rng.next()); // any finite pattern
      if (!std::isfinite(v)) continue;
    } else { // 53 random bits at a magnitude near the formats
      v = std::ldexp((double)(rng.next() >> 11), rng.between(-140, 80));
      if (rng.next() & 1) v = -v;
    }
    ++n;
    const Format to{widths[rng.next() % 10], fracs[rng.next() % 11], (rng.next() & 1) != 0};
    for (Quant q : kQuants) check_from_double(t, v, to, q);
  }
  CHECK(t.cases == 20000LL * 3 * 3);
  CHECK(t.failures == 0);
}

TEST_CASE("to_double gives the exact value of every word of widths 1–10 and from_double gives the "
          "word back in every quantisation mode") {
  Tally t;
  long long words = 0;
  for (const Format& f : small_formats(10, {-64, -3, -1, 0, 1, 5, 9, 10, 13, 127})) {
    for (std::uint64_t bits = 0; bits < (std::uint64_t{1} << f.width); ++bits) {
      ++words;
      const i128 raw = model::raw(bits, f);
      const std::string label = describe(f) + " bits " + hex(bits);
      ++t.cases;
      if (f.raw(bits) != raw) t.fail(label + ": raw " + dec(f.raw(bits)) + ", model " + dec(raw));
      if (f.raw(bits | ~f.mask()) != raw) t.fail(label + ": raw ignores bits above the width");
      if (f.bits_of(raw) != bits) t.fail(label + ": bits_of(raw) " + hex(f.bits_of(raw)));
      const double d = f.to_double(bits);
      if (!std::isfinite(d) || !model::same_value(model::of_double(d), {raw, -f.frac})) {
        t.fail(label + ": to_double " + describe(d) + ", model " + dec(raw) + "·2^" + std::to_string(-f.frac));
        continue;
      }
      const long double ld = f.to_long_double(bits);
      if (ld != (long double)d) t.fail(label + ": to_long_double differs from to_double");
      for (Quant q : kQuants)
        for (Overflow o : {Overflow::wrap, Overflow::saturate, Overflow::error}) {
          ++t.cases;
          const Quantised back = hwsim::from_double(d, f, q, o);
          if (back.bits != bits || back.overflow)
            t.fail(label + ": from_double(to_double) with " + name(q) + "/" + name(o) + " gave " + shown(back));
        }
    }
  }
  CHECK(words == 10LL * 2 * 2046); // 10 fracs × 2 signednesses × Σ_{w=1..10} 2^w
  CHECK(t.cases == words * 10);
  CHECK(t.failures == 0);
}

TEST_CASE("64-bit formats have the full two's-complement range and wrap and saturate at 64 bits") {
  const Format s64{64, 0, true}, u64{64, 0, false};
  CHECK(s64.raw_min() == std::numeric_limits<std::int64_t>::min());
  CHECK(s64.raw_max() == (i128)std::numeric_limits<std::int64_t>::max());
  CHECK(u64.raw_min() == 0);
  CHECK(u64.raw_max() == (i128)std::numeric_limits<std::uint64_t>::max());
  CHECK(u64.mask() == ~std::uint64_t{0});
  CHECK(s64.raw(std::uint64_t{1} << 63) == -model::pow2(63));
  CHECK(s64.raw(~std::uint64_t{0}) == -1);
  CHECK(u64.raw(~std::uint64_t{0}) == model::pow2(64) - 1);
  CHECK(s64.bits_of(-1) == ~std::uint64_t{0});

  // Extremes as doubles: −2^63 is exact; 2^63 − 1 and 2^64 − 1 round to the
  // nearest double, 2^63 and 2^64.
  CHECK(s64.to_double(std::uint64_t{1} << 63) == -0x1p63);
  CHECK(s64.to_double((std::uint64_t{1} << 63) - 1) == 0x1p63);
  CHECK(u64.to_double(~std::uint64_t{0}) == 0x1p64);
  CHECK(s64.min_value() == -0x1p63);
  CHECK(s64.max_value() == 0x1p63);
  CHECK(u64.min_value() == 0.0);
  CHECK(u64.max_value() == 0x1p64);
  CHECK(Format(64, 63, true).to_double(std::uint64_t{1} << 63) == -1.0);
  CHECK(Format(64, 64, false).to_double(std::uint64_t{1} << 63) == 0.5);
  if constexpr (std::numeric_limits<long double>::digits >= 64) {
    CHECK(s64.to_long_double((std::uint64_t{1} << 63) - 1) == (long double)std::numeric_limits<std::int64_t>::max());
    CHECK(u64.to_long_double(~std::uint64_t{0}) == (long double)std::numeric_limits<std::uint64_t>::max());
  }

  const i128 two64 = model::pow2(64), two63 = model::pow2(63);
  struct Case {
    i128 raw;
    Format to;
    std::uint64_t wrapped, saturated;
    bool overflow;
  };
  const Case cases[] = {
      {two64 + 5, u64, 5, ~std::uint64_t{0}, true},
      {two64 - 1, u64, ~std::uint64_t{0}, ~std::uint64_t{0}, false},
      {-1, u64, ~std::uint64_t{0}, 0, true},
      {two63, s64, std::uint64_t{1} << 63, (std::uint64_t{1} << 63) - 1, true},
      {two63 - 1, s64, (std::uint64_t{1} << 63) - 1, (std::uint64_t{1} << 63) - 1, false},
      {-two63, s64, std::uint64_t{1} << 63, std::uint64_t{1} << 63, false},
      {-two63 - 1, s64, (std::uint64_t{1} << 63) - 1, std::uint64_t{1} << 63, true},
      {-two64 - 2, s64, ~std::uint64_t{0} - 1, std::uint64_t{1} << 63, true},
  };
  for (const Case& c : cases) {
    CAPTURE(dec(c.raw));
    CAPTURE(describe(c.to));
    const Quantised w = hwsim::requantize(c.raw, 0, c.to, Quant::truncate, Overflow::wrap);
    const Quantised s = hwsim::requantize(c.raw, 0, c.to, Quant::truncate, Overflow::saturate);
    CHECK(w.bits == c.wrapped);
    CHECK(s.bits == c.saturated);
    CHECK(w.overflow == c.overflow);
    CHECK(s.overflow == c.overflow);
    if (c.overflow)
      CHECK_THROWS_AS(hwsim::requantize(c.raw, 0, c.to, Quant::truncate, Overflow::error), std::out_of_range);
    else CHECK(hwsim::requantize(c.raw, 0, c.to, Quant::truncate, Overflow::error).bits == c.wrapped);
  }

  // Widening far past 128 bits still wraps to the low bits of the exact value.
  CHECK(hwsim::requantize(1, -100, Format{64, 27, true}, Quant::truncate, Overflow::wrap).bits == 0);
  const Quantised far =
      hwsim::requantize(model::pow2(116) + 1, 0, Format{64, 10, true}, Quant::truncate, Overflow::wrap);
  CHECK(far.bits == 0x400); // (2^116 + 1)·2^10 mod 2^64
  CHECK(far.overflow);
  CHECK(hwsim::from_double(0x1p100 + 0x1p48, s64, Quant::truncate, Overflow::wrap).bits == std::uint64_t{1} << 48);
  CHECK(hwsim::from_double(-(0x1p100 + 0x1p48), u64, Quant::truncate, Overflow::wrap).bits == 0xffff'0000'0000'0000ull);
  CHECK(hwsim::from_double(-(0x1p100 + 0x1p48), u64, Quant::truncate, Overflow::saturate).bits == 0);
}

TEST_CASE("negative binary points and binary points beyond the width scale and print correctly") {
  const Format neg{4, -2, true}; // LSB weight 4
  CHECK(neg.str() == "s6.-2");
  CHECK(neg.int_bits() == 6);
  CHECK(neg.lsb() == 4.0);
  CHECK(neg.to_double(1) == 4.0);
  CHECK(neg.to_double(0x8) == -32.0);
  CHECK(neg.max_value() == 28.0);
  CHECK(hwsim::from_double(6.0, neg, Quant::truncate).bits == 1);
  CHECK(hwsim::from_double(6.0, neg, Quant::round_half_up).bits == 2);
  CHECK(hwsim::from_double(6.0, neg, Quant::round_half_even).bits == 2);
  CHECK(hwsim::from_double(10.0, neg, Quant::round_half_even).bits == 2);
  CHECK(hwsim::from_double(-6.0, neg, Quant::round_half_up).bits == 0xf); // −1 LSB: ties to +∞
  CHECK(hwsim::from_double(-6.0, neg, Quant::round_half_even).bits == 0xe);

  const Format tiny{4, 8, false}; // u4.8: four bits all right of the point
  CHECK(tiny.str() == "u-4.8");
  CHECK(tiny.int_bits() == -4);
  CHECK(tiny.lsb() == 0x1p-8);
  CHECK(tiny.max_value() == 15.0 / 256);
  CHECK(tiny.to_double(0xf) == 15.0 / 256);
  CHECK(hwsim::from_double(15.0 / 256, tiny).bits == 0xf);
  CHECK(hwsim::from_double(15.5 / 256, tiny, Quant::truncate).bits == 0xf);
  CHECK(hwsim::from_double(15.5 / 256, tiny, Quant::round_half_even, Overflow::saturate).bits == 0xf);
  CHECK(hwsim::from_double(15.5 / 256, tiny, Quant::round_half_even, Overflow::saturate).overflow);
  CHECK(hwsim::from_double(15.5 / 256, tiny, Quant::round_half_even, Overflow::wrap).bits == 0);
  CHECK_THROWS_AS(hwsim::from_double(1.0 / 16, tiny), std::out_of_range);
  CHECK(hwsim::parse_format("u-4.8") == tiny);
  CHECK(hwsim::parse_format("s6.-2") == neg);
}

TEST_CASE("non-finite doubles are rejected and overflow errors name the format") {
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::quiet_NaN(), INFINITY,
                        -INFINITY};
  for (double v : bad)
    for (Quant q : kQuants)
      for (Overflow o : {Overflow::wrap, Overflow::saturate, Overflow::error})
        CHECK_THROWS_AS(hwsim::from_double(v, Format{16, 15, true}, q, o), std::invalid_argument);

  CHECK_THROWS_WITH_AS(hwsim::from_double(1.0, Format{16, 15, true}), doctest::Contains("s1.15"), std::out_of_range);
  CHECK_THROWS_WITH_AS(hwsim::from_double(-0.25, Format{8, 8, false}), doctest::Contains("u0.8"), std::out_of_range);
  CHECK_THROWS_WITH_AS(hwsim::from_double(0.5, Format{4, 8, false}), doctest::Contains("u-4.8"), std::out_of_range);
  CHECK_THROWS_WITH_AS(hwsim::requantize(300, 0, Format{8, 0, false}, Quant::truncate, Overflow::error),
                       doctest::Contains("u8.0"), std::out_of_range);
  CHECK_THROWS_WITH_AS(hwsim::requantize(-129, 2, Format{6, 0, true}, Quant::truncate, Overflow::error),
                       doctest::Contains("s6.0"), std::out_of_range);
  CHECK_THROWS_WITH_AS(hwsim::requantize(100, 0, Format{4, -2, true}, Quant::truncate, Overflow::error),
                       doctest::Contains("s6.-2"), std::out_of_range);
  try {
    (void)hwsim::from_double(3.0, Format{16, 15, true});
    FAIL("no exception");
  } catch (const std::out_of_range& e) {
    const std::string what = e.what();
    CHECK(what.find("s1.15") != std::string::npos);
    CHECK(what.find('3') != std::string::npos); // the offending value
  }
}

TEST_CASE("parse_format reads the form Format::str writes and rejects anything else") {
  CHECK(hwsim::parse_format("s1.15") == Format{16, 15, true});
  CHECK(hwsim::parse_format("u0.8") == Format{8, 8, false});
  CHECK(hwsim::parse_format("s18.-2") == Format{16, -2, true});
  CHECK(hwsim::parse_format("u1.0") == Format{1, 0, false});
  CHECK(hwsim::parse_format("s64.0") == Format{64, 0, true});
  CHECK(hwsim::parse_format("u-63.127") == Format{64, 127, false});
  CHECK(hwsim::parse_format("u128.-64") == Format{64, -64, false});
  CHECK(Format{16, 15, true}.str() == "s1.15");
  CHECK(Format{8, 8, false}.str() == "u0.8");
  CHECK(Format::bit() == Format{1, 0, false});
  CHECK(Format::s(16, 15) == Format{16, 15, true});
  CHECK(Format::u(8, 8) == Format{8, 8, false});

  // str and parse_format are inverse over the whole valid range.
  int round_trips = 0, failures = 0;
  for (int w = 1; w <= 64; ++w)
    for (int f = -64; f <= 127; ++f)
      for (bool s : {false, true}) {
        const Format fmt{w, f, s};
        ++round_trips;
        if (!(hwsim::parse_format(fmt.str()) == fmt) && ++failures <= 12)
          FAIL_CHECK(describe(fmt) << " prints as " << fmt.str() << " which does not parse back");
      }
  CHECK(round_trips == 64 * 192 * 2);
  CHECK(failures == 0);

  // clang-format off
  for (const char* text :
       {"", "s", "s1", "s1.", "s.1", "x1.2", "S1.15", "s1.2x", "s1.2.3", "s1,15", "s70.0", "u0.0",
        "s-1.1", "u65.0", "s1.128", "u64.-65", "sx.1", "s1.x", "s99999999999.1", "s1.99999999999",
        "s2147483647.1", "s-2147483648.-1"}) {
    // clang-format on
    CAPTURE(text);
    CHECK_THROWS_AS(hwsim::parse_format(text), std::invalid_argument);
  }
  CHECK_THROWS_WITH_AS(hwsim::parse_format("x1.2"), doctest::Contains("x1.2"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(hwsim::parse_format("s70.0"), doctest::Contains("s70.0"), std::invalid_argument);
}

TEST_CASE("validate accepts widths 1–64 and binary points −64…127 only") {
  CHECK_NOTHROW(Format(1, 0, false).validate());
  CHECK_NOTHROW(Format(64, 127, true).validate());
  CHECK_NOTHROW(Format(64, -64, false).validate());
  CHECK_THROWS_AS(Format(0, 0, false).validate(), std::invalid_argument);
  CHECK_THROWS_AS(Format(65, 0, true).validate(), std::invalid_argument);
  CHECK_THROWS_AS(Format(-1, 0, true).validate(), std::invalid_argument);
  CHECK_THROWS_AS(Format(8, -65, true).validate(), std::invalid_argument);
  CHECK_THROWS_AS(Format(8, 128, false).validate(), std::invalid_argument);
}
