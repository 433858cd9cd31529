// The word formats of Fig. 4.10's blocks (F = frac_bits, default 16), and why
// (fig4_10.cpp's table).
#pragma once

#include "hwsim/fixed/format.hpp"

namespace hwsim::figures::subsystem {

/// N, L, H, V, cos γ and the dot products: s2.F.
inline Format unit_f(int f) { return Format::s(f + 2, f); }
/// The ambient term, ACC and the sums: u3.F (k lights add up to below 8).
inline Format colour_f(int f) { return Format::u(f + 3, f); }
/// kd·I_d: u2.F.
inline Format kd_f(int f) { return Format::u(f + 2, f); }
/// LA and ΔL: s3.(F+10) (255 additions of a rounded ΔL stay within 0.12 LSB).
inline Format step_f(int f) { return Format::s(f + 13, f + 10); }
/// A pixel address of the line buffers and FB: u8.
inline Format addr_f() { return Format::u(8, 0); }

} // namespace hwsim::figures::subsystem
