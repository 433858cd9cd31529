// Formats as text and doubles, and requantisation's error case; the
// arithmetic is hwsim/fixed/requantize.hpp's. Doubles appear only at the host
// boundary.
#include "hwsim/fixed/format.hpp"
#include "hwsim/fixed/requantize.hpp"

#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace hwsim {

double Format::lsb() const { return std::ldexp(1.0, -frac); }

double Format::to_double(std::uint64_t b) const { return std::ldexp((double)raw(b), -frac); }

long double Format::to_long_double(std::uint64_t b) const { return std::ldexp((long double)raw(b), -frac); }

double Format::min_value() const { return std::ldexp((double)raw_min(), -frac); }
double Format::max_value() const { return std::ldexp((double)raw_max(), -frac); }

std::string Format::str() const { return fmt::format("{}{}.{}", is_signed ? 's' : 'u', width - frac, frac); }

void Format::validate() const {
  if (width < 1 || width > 64) throw std::invalid_argument(fmt::format("word width {} outside 1–64", width));
  if (frac < -64 || frac > 127) throw std::invalid_argument(fmt::format("binary point {} outside −64…127", frac));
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

Quantised requantize(i128 raw, int from_frac, Format to, Quant q, Overflow o) {
  const Quantised r = requantize128(raw, from_frac, to, q, o);
  if (r.overflow && o == Overflow::error)
    throw std::out_of_range(fmt::format("value {} does not fit {} (range {} … {})", std::ldexp((double)raw, -from_frac),
                                        to.str(), to.min_value(), to.max_value()));
  return r;
}

Quantised from_double(double value, Format to, Quant q, Overflow o) {
  if (!std::isfinite(value)) throw std::invalid_argument(fmt::format("value {} is not a finite number", value));
  // value = m · 2^e exactly, m an integer of at most 53 bits: requantise it.
  int e = 0;
  const double m = std::frexp(value, &e);
  const auto raw = static_cast<std::int64_t>(std::ldexp(m, 53));
  return requantize(raw, 53 - e, to, q, o);
}

} // namespace hwsim
