// The benchmark's contract, shared by `hwsim bench` and every C++ peer (the
// Verilog testbenches spell the same thing in Verilog): the stimulus each
// schematic is driven with, clock by clock, and the hash of its outputs that
// proves two engines computed the same bits. Plain integers only, so that
// every engine sees the same words: no doubles, no formats.
#pragma once

#include "blocks/numerics/splitmix.hpp"

#include <cstdint>

namespace hwsim::peers {

/// The sweeps' generator: one draw per span (fig3_2) or per clock (fig3_6).
using numerics::SplitMix64;

/// FNV-1a over 64-bit words: h = (h ^ w) · 0x100000001b3. Every output word
/// of every clock goes in, so equal hashes mean equal outputs (up to a 2^−64
/// collision).
struct Hash {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void mix(std::uint64_t w) { h = (h ^ w) * 0x100000001b3ull; }
};

/// The seed every engine uses.
inline constexpr std::uint64_t seed = 1;

// ---- fig3_2: spans back to back ------------------------------------------
// Each span is loaded (inputs written, start raised for its first clock) as
// soon as the previous one is done, so every clock does work. The hash takes,
// in order, each frame-buffer write (address, then data) and, when a span is
// done, the clocks it took. A run of N clocks stops after clock N, possibly in
// the middle of a span (its writes so far are hashed).
//
// The words, in the default formats (frac_bits 16): angles s3.26 (29 bits),
// cos β s2.16 (18 bits), m − 1 u10. One draw r per span and a second r2:
//   m = 2 + r[7:0]                       2 … 257 pixels
//   φ target = r[33:8]                   [0, 1) rad
//   Δφ = φ target / (m − 1), φ = (m − 1)·Δφ  (the set-up contract: φ is exactly (m−1)·Δφ)
//   ψ = r[60:34] − 2^25                  [−0.5, 1.5) rad: feet before, inside and past the span
//   cos β = r2[16:0] − 2^16              [−1, 1)
struct Span32 {
  std::uint64_t dphi, phi, psi, cos_beta, m1; // words, masked to their widths
};
inline Span32 next_span(SplitMix64& rng) {
  const std::uint64_t r = rng.next(), r2 = rng.next();
  const std::uint64_t m = 2 + (r & 0xff);
  const std::uint64_t target = (r >> 8) & 0x3ffffff;
  const std::uint64_t dphi = target / (m - 1);
  Span32 s;
  s.dphi = dphi;
  s.phi = dphi * (m - 1);
  s.psi = (((r >> 34) & 0x7ffffff) - 0x2000000) & 0x1fffffff;
  s.cos_beta = ((r2 & 0x1ffff) - 0x10000) & 0x3ffff;
  s.m1 = m - 1;
  return s;
}

// ---- fig3_6: one pixel a clock -------------------------------------------
// start is held high, so RG1–RG5 load on every clock; before clock k the
// inputs of pixel k are written, and after it W and the R, G, B products
// (which follow RG1–RG5 combinationally) are hashed: W, R, G, B.
//   cos γ = 2^16 − r[13:0]   (0.75, 1] in s2.16: inside and outside the lobe
//   n = r[21:14]             0 … 255
//   ks R, G, B = r[37:22], r[53:38], r[63:48]   [0, 1) in u1.16
struct Pixel36 {
  std::uint64_t cos_gamma, n, ks_r, ks_g, ks_b;
};
inline Pixel36 next_pixel(SplitMix64& rng) {
  const std::uint64_t r = rng.next();
  return {0x10000 - (r & 0x3fff), (r >> 14) & 0xff, (r >> 22) & 0xffff, (r >> 38) & 0xffff, (r >> 48) & 0xffff};
}

} // namespace hwsim::peers
