// Default word formats shared by the devices, and why.
#pragma once

#include "hwsim/fixed/format.hpp"

namespace hwsim::figures::formats {

/// A unit-vector component or a cosine: signed, 2 integer bits (sign and
/// the 1 of ±1.0, which must be representable), 16 fraction bits — 18 bits,
/// the operand width of the common FPGA multiplier, LSB 1.5·10⁻⁵.
inline Format unit(int frac = 16) { return Format::s(2 + frac, frac); }
/// Coefficients and sums of polynomial terms that reach beyond ±2: 8 integer
/// bits (the arccos table's largest coefficient is 74.5) and the unit's fraction.
inline Format coeff(int frac = 16) { return Format::s(8 + frac, frac); }

} // namespace hwsim::figures::formats
