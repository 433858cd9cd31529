// Quantisation and overflow arithmetic on 128-bit intermediates. Every rule is
// exact integer arithmetic; doubles appear only at the host boundary.
#include "hwsim/fixed/format.hpp"

#include <cmath>
#include <fmt/format.h>

namespace hwsim {

double Format::lsb() const { return std::ldexp(1.0, -frac); }

double Format::to_double(std::uint64_t b) const { return std::ldexp((double)raw(b), -frac); }

long double Format::to_long_double(std::uint64_t b) const {
  return std::ldexp((long double)raw(b), -frac);
}

double Format::min_value() const { return std::ldexp((double)raw_min(), -frac); }
double Format::max_value() const { return std::ldexp((double)raw_max(), -frac); }

std::string Format::str() const {
  return fmt::format("{}{}.{}", is_signed ? 's' : 'u', width - frac, frac);
}

void Format::validate() const {
  if (width < 1 || width > 64)
    throw std::invalid_argument(fmt::format("word width {} outside 1–64", width));
  if (frac < -64 || frac > 127)
    throw std::invalid_argument(fmt::format("binary point {} outside −64…127", frac));
}

Format parse_format(const std::string& text) {
  // s<int>.<frac>: width = int + frac.
  if (text.size() < 4 || (text[0] != 's' && text[0] != 'u'))
    throw std::invalid_argument(fmt::format("format '{}' is not of the form s1.15 or u0.8", text));
  auto dot = text.find('.');
  if (dot == std::string::npos)
    throw std::invalid_argument(fmt::format("format '{}' is not of the form s1.15 or u0.8", text));
  try {
    std::size_t used1 = 0, used2 = 0;
    int ib = std::stoi(text.substr(1, dot - 1), &used1);
    int fb = std::stoi(text.substr(dot + 1), &used2);
    if (used1 != dot - 1 || used2 != text.size() - dot - 1) throw std::invalid_argument("");
    if ((long long)ib + fb < 1 || (long long)ib + fb > 64) throw std::invalid_argument("");
    Format f{ib + fb, fb, text[0] == 's'};
    f.validate();
    return f;
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument(fmt::format("format '{}' is not of the form s1.15 or u0.8", text));
  } catch (const std::out_of_range&) {
    throw std::invalid_argument(fmt::format("format '{}' is out of range", text));
  }
}

namespace {

// Drops `s` > 0 fraction bits of `raw` with rule `q`.
i128 drop_bits(i128 raw, int s, Quant q) {
  if (s >= 126) {
    // |raw| < 2^120: the quotient is 0 or −1 and no tie is possible.
    return (q == Quant::truncate && raw < 0) ? -1 : 0;
  }
  const i128 floor_q = raw >> s; // arithmetic shift: floor division (C++20)
  const i128 rem = raw - (floor_q << s);
  const i128 half = (i128)1 << (s - 1);
  switch (q) {
  case Quant::truncate: return floor_q;
  case Quant::round_half_up: return rem >= half ? floor_q + 1 : floor_q;
  case Quant::round_half_even:
    if (rem > half) return floor_q + 1;
    if (rem == half) return (floor_q & 1) ? floor_q + 1 : floor_q;
    return floor_q;
  }
  return floor_q;
}

Quantised fit(i128 q, Format to, Overflow o, auto describe) {
  Quantised r;
  const i128 lo = to.raw_min(), hi = to.raw_max();
  if (q < lo || q > hi) {
    r.overflow = true;
    switch (o) {
    case Overflow::wrap: break;
    case Overflow::saturate: q = q < lo ? lo : hi; break;
    case Overflow::error:
      throw std::out_of_range(fmt::format("value {} does not fit {} (range {} … {})", describe(),
                                          to.str(), to.min_value(), to.max_value()));
    }
  }
  r.bits = to.bits_of(q);
  return r;
}

} // namespace

Quantised detail::requantize_general(i128 raw, int from_frac, Format to, Quant q, Overflow o) {
  const int s = from_frac - to.frac;
  i128 v;
  if (s > 0) {
    v = drop_bits(raw, s, q);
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
  } else {
    v = raw;
  }
  return fit(v, to, o, [&] {
    return fmt::format("{}", std::ldexp((double)raw, -from_frac));
  });
}

Quantised from_double(double value, Format to, Quant q, Overflow o) {
  if (!std::isfinite(value))
    throw std::invalid_argument(fmt::format("value {} is not a finite number", value));
  const long double x = std::ldexp((long double)value, to.frac); // exact scaling
  long double f = std::floor(x);
  const long double d = x - f; // exact
  switch (q) {
  case Quant::truncate: break;
  case Quant::round_half_up:
    if (d >= 0.5L) f += 1;
    break;
  case Quant::round_half_even:
    if (d > 0.5L || (d == 0.5L && std::fmod(f, 2.0L) != 0)) f += 1;
    break;
  }
  i128 v;
  if (f > 0x1p100L || f < -0x1p100L) {
    // Out of range: keep the low 64 bits (f is an integer, so fmod is exact)
    // under an offset of ±2^100, as in requantize.
    const long double low = std::fmod(f, 0x1p64L);
    v = (i128)low + (f > 0 ? (i128)1 << 100 : -((i128)1 << 100));
  } else {
    v = (i128)f;
  }
  return fit(v, to, o, [&] { return fmt::format("{}", value); });
}

} // namespace hwsim
