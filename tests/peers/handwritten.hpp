// Figs. 3.2 and 3.6 as hand-written C++ loops: the schematics' registers as
// plain integers, their combinational logic as expressions, one iteration a
// clock — what a programmer who knows this one netlist would write. No
// kernel, no events, nothing generic: the practical limit a simulator can
// approach. Written from blocks/figures/ch3/fig3_2.cpp and fig3_6.cpp (default
// parameters) and bit-exact to them: the bench compares the hashes, and
// tests/host/bench_test.cpp runs these against hwsim in the test suite.
#pragma once

#include "tests/peers/peer_common.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace hwsim::peers {

struct Outcome {
  std::uint64_t clocks = 0, pixels = 0, hash = 0;
};

/// fig3_2 (frac_bits 16, prom_addr_bits 14, prom_data_bits 18) for `n`
/// clocks of the workload.hpp stimulus. `prom`: 2^14 words (the past-end rule
/// applied), `crom`: 16.
inline Outcome handwritten_fig3_2(std::uint64_t n, const std::vector<std::uint64_t>& prom,
                                  const std::vector<std::uint64_t>& crom) {
  constexpr std::uint64_t m29 = (std::uint64_t{1} << 29) - 1;

  SplitMix64 rng(seed);
  Hash h;
  // Registers (all zero after elaboration) and the host's input buses.
  std::uint64_t rg1 = 0, rg2 = 0, psm = 0, ct = 0, upc = 0;
  bool busy = false, done = false, start = false;
  std::uint64_t dphi = 0, phi = 0, psi = 0, cos_beta = 0, m1 = 0;
  std::uint64_t clocks = 0, pixels = 0, k = 0;

  const auto load = [&] {
    const Span32 s = next_span(rng);
    dphi = s.dphi, phi = s.phi, psi = s.psi, cos_beta = s.cos_beta, m1 = s.m1;
    start = true;
    k = 0;
  };
  load();
  while (clocks < n) {
    // Before the edge: the settled combinational values.
    const std::uint64_t word = crom[busy ? upc : 0];
    const std::uint64_t ctl = (busy || start) ? word & 0x1ff : 0;
    const std::uint64_t sm = (phi + (~psi & m29)) & m29; // Sm: φ + ~ψ, carry-in 0
    const bool psm_sign = psm >> 28, sm_sign = sm >> 28;
    const bool we = (ctl >> 8) & 1, up = (ctl >> 7) & 1;
    const bool wg = we && !psm_sign;
    const bool tc = up ? ct == 0x3ff : ct == 0;
    const bool eq = ct == m1;
    const std::int64_t prod = sext(rg2, 18) * sext(prom[(psm >> 14) & 0x3fff], 18);
    const std::uint64_t mul =
        static_cast<std::uint64_t>(clamp(round_half_even(prod, 16), -(1 << 17), (1 << 17) - 1)) & 0x3ffff;
    if (wg) { // the frame buffer's write port
      h.mix(ct);
      h.mix(mul);
      ++pixels;
    }
    // The edge: every register from the values before it.
    const std::uint64_t rg1_before = rg1;
    if (ctl & 1) rg1 = dphi;
    if (ctl & 2) rg2 = cos_beta;
    if (ctl & 8) psm = (ctl & 4) ? sm : psi;
    else if (ctl & 16) psm = (psm + ~rg1_before + 1) & m29; // PSm's sub (carry-in P) wired to 1
    if (ctl & 32) ct = 0;
    else if (ctl & 64) ct = m1;
    else if (wg) ct = (up ? ct + 1 : ct - 1) & 0x3ff;
    if (busy || start) {
      if ((word >> 17) & 1) {
        busy = false, done = true, upc = 0;
      } else {
        const std::uint64_t sel = (word >> 9) & 0xf;
        const bool status[4] = {psm_sign, sm_sign, tc, eq};
        const bool taken = sel == 1 || (sel >= 2 && sel < 10 && (status[(sel - 2) / 2] != (sel & 1)));
        upc = (taken ? (word >> 13) & 0xf : (busy ? upc : 0) + 1) & 0xf;
        busy = true, done = false;
      }
    }
    ++clocks;
    if (++k == 1) start = false;
    if (done && !busy) {
      h.mix(k);
      load();
    }
  }
  return {clocks, pixels, h.h};
}

/// fig3_6 (frac_bits 16, n_bits 8, clamp=prom) for `n` clocks. `prom`: 256
/// boundary words, `crom`: 2.
inline Outcome handwritten_fig3_6(std::uint64_t n, const std::vector<std::uint64_t>& prom,
                                  const std::vector<std::uint64_t>& crom) {
  constexpr std::int64_t s18_lo = -(1 << 17), s18_hi = (1 << 17) - 1, u17_hi = (1 << 17) - 1;

  SplitMix64 rng(seed);
  Hash h;
  std::uint64_t rg1 = 0, rg2 = 0, rg3 = 0, rg4 = 0, rg5 = 0, upc = 0;
  bool busy = false, done = false;
  const bool start = true; // held high: a pixel every clock
  Pixel36 in = next_pixel(rng);

  std::uint64_t clocks = 0;
  for (; clocks < n; ++clocks) {
    // The edge: the sequencer's RG.en loads RG1–RG5.
    const std::uint64_t word = crom[busy ? upc : 0];
    if ((busy || start) && (word & 1)) {
      rg1 = in.cos_gamma, rg2 = in.n, rg3 = in.ks_r, rg4 = in.ks_g, rg5 = in.ks_b;
    }
    if (busy || start) {
      if ((word >> 3) & 1) {
        busy = false, done = true, upc = 0;
      } else {
        const std::uint64_t sel = (word >> 1) & 1;
        upc = (sel == 1 ? (word >> 2) & 1 : (busy ? upc : 0) + 1) & 1;
        busy = true, done = false;
      }
    }
    // After it: the datapath settles.
    const std::int64_t c = sext(rg1, 18);
    // Sm1: cos γ − 1, saturating. MUL1: × n/2 (RG2's bits as u7.1), the
    // product's last bit truncated. Sm2: t = that + 1. MUL2: t², to nearest
    // even. CMP and BK: W = t² where cos γ is above the boundary word, else 0.
    const std::int64_t sm1 = clamp(c - 65536, s18_lo, s18_hi);
    const std::int64_t mul1 = clamp((sm1 * static_cast<std::int64_t>(rg2)) >> 1, s18_lo, s18_hi);
    const std::int64_t sm2 = clamp(mul1 + 65536, s18_lo, s18_hi);
    const std::int64_t mul2 = clamp(round_half_even(sm2 * sm2, 16), 0, u17_hi);
    const std::int64_t w = c > sext(prom[rg2], 18) ? mul2 : 0;
    const auto colour = [&](std::uint64_t ks) {
      return static_cast<std::uint64_t>(clamp(round_half_even(w * static_cast<std::int64_t>(ks), 16), 0, u17_hi));
    };
    h.mix(static_cast<std::uint64_t>(w));
    h.mix(colour(rg3));
    h.mix(colour(rg4));
    h.mix(colour(rg5));
    in = next_pixel(rng);
  }
  (void)done;
  return {clocks, clocks, h.h};
}

/// A hand-written peer's main: its arguments, the ROM images of schematic
/// `id` (ID_prom.hex and ID_crom.hex in --roms, of the sizes given), then
/// `loop(clocks, prom, crom)` timed and reported.
template <class Loop> int handwritten_main(int argc, char** argv, const std::string& id, std::size_t prom_words,
                                           std::size_t crom_words, Loop loop) {
  const Args a = parse_args(argc, argv);
  if (!a.vcd.empty()) fail("the hand-written loop does not trace");
  const auto prom = load_image(a.roms + "/" + id + "_prom.hex", prom_words);
  const auto crom = load_image(a.roms + "/" + id + "_crom.hex", crom_words);
  const Stopwatch t0;
  const Outcome r = loop(a.clocks, prom, crom);
  const double wall = t0.wall(), cpu = t0.cpu();
  report(r.clocks, r.pixels, r.hash, wall, cpu);
  return 0;
}

} // namespace hwsim::peers
