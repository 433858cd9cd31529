// What the quadratic-interpolation span devices (Figs. 2.9a, 2.9b, 2.10)
// share: the span's set-up — N_c by the h device (CentreNormal), G, P, Q by
// Fig. 2.8 (GpqBlock), Δt = 1/(m − 1) from a table, the pixel counter — and
// the result sinks (docs/THESIS.md §3.2, §3.3, §5.6). Their benches share the ports,
// the float references and the sweep (blocks/benches/ch2/quad_span.hpp).
//
// Spans include both ends: pixel i at t = i/(m − 1), so n[0] = N_l and
// n[m − 1] = N_p. Where the thesis divides by m (Δt = 1/m), we divide by
// m − 1 (docs/THESIS.md §5.6).
//
// Formats (F = frac_bits, X = F + 6, T = F + 9):
//   na, nb, n      s2.F   unit components (sign, the 1 of ±1.0, F fraction)
//   r, N_c         s2.X   the 6 guard bits keep the set-up's rounding small:
//                         |δN_c| ≤ |S|·δh + √3/2·2^−X with δh ≤ (d/2 + (d+1)/2
//                         + 0.354·3/2)·2^−X (Horner roundings, coefficient
//                         words, the dot product's three roundings through
//                         |h'| ≤ 0.354) — ≤ 8.9·2^−X = 0.14 LSB of F; and
//                         N(t) moves by 4t(1 − t)·δN_c ≤ δN_c
//   h              s3.X   (HPoly)
//   G, P, Q, sums  s5.X   exact sums of the above (GpqLane)
//   t, Δt          u1.T   t = iΔt accumulates the rounding of Δt: at the last
//                         pixel (m − 1)·2^−(T+1) ≤ 255·2^−(F+10) = 0.25 LSB
//                         in t, ≤ 0.4 LSB in N (|N'| ≤ 1.6 on the domain) —
//                         so n[m − 1] = N_p to within half an LSB
//   m              u9     2–256 (the domain); 257–511 run, with a warning
#pragma once

#include "blocks/figures/ch2/fig2_8.hpp"
#include "blocks/figures/ch2/h_block.hpp"
#include "blocks/figures/ch2/span_normals.hpp"
#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/counter.hpp"
#include "blocks/primitives/half_lsb_wire.hpp"
#include "blocks/primitives/prom.hpp"
#include "blocks/primitives/sink.hpp"
#include "microcode/sequencer.hpp"

#include <array>
#include <vector>

namespace hwsim::figures {

namespace quad {

/// The word formats of a span device (see the file comment).
struct Formats {
  int F, X, T;
  explicit Formats(int frac) : F(frac), X(frac + kGuardBits), T(frac + 9) {}
  Format unit() const { return Format::s(2 + F, F); }
  Format inner() const { return Format::s(2 + X, X); }
  Format sum() const { return GpqLane::sum_format(X); }
  Format t() const { return Format::u(1 + T, T); }
  static Format m() { return Format::u(9, 0); }
};

} // namespace quad

/// The base of the span devices: the set-up and the sinks.
class QuadraticSpan : public SpanNormals {
public:
  struct Config {
    std::vector<double> h;      ///< h(r)'s coefficients a0..ad (the centre normal's scale)
    int frac = 16;              ///< F
    microcode::Program program; ///< assembled against the control word it declares
  };

  const quad::Formats& formats() const { return fm_; }

protected:
  /// `ct_offset`: CT is loaded with m − ct_offset. `q_frac`: the fraction of
  /// the rounded Q' words QX–QZ. Where `at` says (SpanNormals).
  QuadraticSpan(const Placement& at, std::string name, const Config& c, int ct_offset, int q_frac);
  /// Binds CT and the sinks to `seq`, and the sinks' data to `out` (s2.F
  /// words): the span's stream, which ends with `seq`'s done.
  /// CT loads SmM's m − offset, or `ct_load` where given (a scheme that
  /// counts something other than pixels wires it from SmM).
  void wire_common(microcode::Sequencer& seq, std::array<const Signal*, 3> out, const Signal* ct_load = nullptr);

private:
  quad::Formats fm_;

public:
  blocks::Constant zero, one;     // tie-offs
  CentreNormal hn;                // HN: r, h(r), N_c
  GpqBlock gpq;                   // GPQ: Fig. 2.8, lanes X, Y, Z
  blocks::HalfLsbWire qx, qy, qz; // QX–QZ: Q + ½ LSB, the rounding constant
  blocks::Prom dt;                // DT: Δt = 1/(m − 1), addressed by m
  blocks::Constant kct;           // the CT offset (a tie)
  blocks::Adder smm;              // SmM: m − offset, CT's load value
  blocks::Counter ct;             // CT: pixels left (tc = the thesis's Kin)
  blocks::Sink nx, ny, nz;        // NX–NZ: the pixel normals, one a clock
};

} // namespace hwsim::figures
