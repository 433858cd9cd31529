// What the quadratic-interpolation span schematics (Figs. 2.9a, 2.9b, 2.10)
// share: the span's set-up — N_c by the h device (CentreNormal), G, P, Q by
// Fig. 2.8 (GpqBlock), Δt = 1/(m − 1) from a table, the pixel counter — the
// ports, the result sinks, the float references and the sweep (docs/THESIS.md §3.2,
// §3.3, §5.6).
//
// Spans include both ends: pixel i at t = i/(m − 1), so n[0] = N_l and
// n[m − 1] = N_p. Where the thesis divides by m (Δt = 1/m), we divide by
// m − 1 (docs/THESIS.md §5.6).
//
// Two references, and which is which:
//  - reference() — the exact quadratic: G, P, Q in double from N_l, the
//    exact unit centre (N_l + N_p)/|N_l + N_p| and N_p, at t = i/(m − 1).
//    Against it the error table shows the hardware's error: the h
//    polynomial's and the rounding.
//  - sweep_analysis() — that exact quadratic against the unit slerp normal,
//    the method's own error (it grows to 1.6° at 90°: the 0.1° target is met
//    only up to about 32°), and the hardware against the scheme in double
//    (same h polynomial), which isolates the rounding.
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

#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/counter.hpp"
#include "blocks/primitives/half_lsb_wire.hpp"
#include "blocks/primitives/prom.hpp"
#include "blocks/figures/ch2/fig2_8.hpp"
#include "blocks/figures/ch2/h_block.hpp"
#include "blocks/figures/ch2/norm_common.hpp"
#include "blocks/primitives/sink.hpp"
#include "microcode/sequencer.hpp"

#include <array>

namespace hwsim::schematics {

namespace quad {

using Vec = std::array<double, 3>;

/// G, P, Q of one span.
struct Coeffs {
  Vec g, p, q;
};

// The vector helpers the normalisation schematics share.
using normc::angle_deg;
using normc::at_angle;
using normc::dot;
using normc::norm;
using normc::random_unit;
using normc::slerp;
/// G, P, Q from N_l, N_c, N_p (the printed formulas).
Coeffs coeffs(const Vec& nl, const Vec& np, const Vec& nc);
/// Q + P t + G t².
Vec eval(const Coeffs& c, double t);
/// The exact unit centre (N_l + N_p)/|N_l + N_p|.
Vec centre_exact(const Vec& nl, const Vec& np);
/// The scheme's centre h(N_l·N_p)·(N_l + N_p) with the polynomial `a`.
Vec centre_poly(const Vec& nl, const Vec& np, const std::vector<double>& a);

/// The word formats of a span schematic (see the file comment).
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

/// The base of the span schematics: ports, set-up, sinks, references, sweep.
class QuadraticSpan : public Schematic {
public:
  std::vector<PortSpec> ports() const override;
  void load(const Values& in) override;
  Values outputs() const override;
  Values reference(const Values& in) const override;
  std::map<std::string, std::string> parameters() const override;
  std::vector<Values> sweep_inputs(std::size_t samples, std::uint64_t seed,
                                   const std::map<std::string, Range>& ranges) const override;
  std::vector<SweepDimension> sweep_dimensions() const override { return scalar_dimensions({"m"}); } // the end normals are drawn at random
  std::pair<std::string, std::vector<std::string>> sweep_variants() const override {
    return {"coeffs", h_sweep_sets()};
  }
  std::vector<Table> sweep_analysis(std::size_t samples) override;
  std::vector<std::string> domain_warnings(const Values& in) const override;

  const quad::Formats& formats() const { return fm_; }
  const approx::CoeffSet& set() const { return set_; }
  /// The hardware's G, P, Q (after load and settle): exact values of the
  /// set-up words, Q = the quantised N_l.
  quad::Coeffs hardware_coeffs() const;
  /// The hardware's Δt (DT.data) after load.
  double delta_t() const { return dt.data.to_double(); }
  /// The scheme in double: poly-h centre from the given (quantised) ends,
  /// at t = i/(m − 1).
  std::vector<double> scheme_double(const Values& in) const;

  /// Controls and status every span program has: CT.load, CT.en, OUT.valid; CT.tc.
  static std::vector<microcode::ControlField> common_controls();
  static std::vector<microcode::StatusInput> common_status();

protected:
  /// `ct_offset`: CT is loaded with m − ct_offset. `q_frac`: the fraction of
  /// the rounded Q' words QX–QZ. `extra_params`: the derived schematic's own.
  QuadraticSpan(Simulator& sim, const std::string& id, const Params& p, int ct_offset, int q_frac,
                std::initializer_list<const char*> extra_params);
  /// Assembles the built-in program `id` or the user's (Params::microcode_text);
  /// `extra_status` follows common_status() (the schematic binds them).
  static microcode::Program program_of(const Params& p, const std::string& id,
                                       std::vector<microcode::ControlField> fields,
                                       std::vector<microcode::StatusInput> extra_status = {});
  /// Binds CT and the sinks to `seq`, and the sinks' data to `out` (s2.F words).
  /// CT loads SmM's m − offset, or `ct_load` where given (a scheme that
  /// counts something other than pixels wires it from SmM).
  void wire_common(microcode::Sequencer& seq, std::array<const Signal*, 3> out, const Signal* ct_load = nullptr);
  /// Scheme-specific analysis tables after the shared ones.
  virtual std::vector<Table> scheme_analysis(std::size_t samples) {
    (void)samples;
    return {};
  }

private:
  quad::Formats fm_;
  const approx::CoeffSet& set_;
  double angle_lo_ = 0, angle_hi_ = 90; // the sweep's span angles, degrees
  std::map<std::string, std::string> params_;

public:
  Signal nax, nay, naz; // N_l (input register)
  Signal nbx, nby, nbz; // N_p (input register)
  Signal m;             // span length (input register)
  blocks::Constant zero, one; // tie-offs
  CentreNormal hn;        // HN: r, h(r), N_c
  GpqBlock gpq;           // GPQ: Fig. 2.8, lanes X, Y, Z
  blocks::HalfLsbWire qx, qy, qz; // QX–QZ: Q + ½ LSB, the rounding constant
  blocks::Prom dt;        // DT: Δt = 1/(m − 1), addressed by m
  blocks::Constant kct;   // the CT offset (a tie)
  blocks::Adder smm;      // SmM: m − offset, CT's load value
  blocks::Counter ct;     // CT: pixels left (tc = the thesis's Kin)
  blocks::Sink nx, ny, nz; // NX–NZ: the pixel normals, one a clock
};

} // namespace hwsim::schematics
