// Fig. 3.2 — cos γ = cos β · cos(ψ − tΔφ) along a span, one pixel a clock:
// accumulating adder PSm (subtract mode) steps the angle from the foot of H,
// a PROM of cosines and multiplier MUL form cos γ; the left part of the span
// runs from N_a until PSm's sign, the right part from N_b back toward the
// foot with the same sign stop. Microcoded (microcode/fig3_2.uc).
//
// Also here: the host-side set-up from N_a, N_b, H to φ, Δφ, cos β, ψ
// (docs/THESIS.md §4.2.1), in double, which the renderer uses as well.
#pragma once

#include "blocks/primitives/accumulating_adder.hpp"
#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/comparator.hpp"
#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/counter.hpp"
#include "blocks/primitives/multiplexer.hpp"
#include "blocks/primitives/multiplier.hpp"
#include "blocks/primitives/prom.hpp"
#include "blocks/primitives/register.hpp"
#include "blocks/primitives/sink.hpp"
#include "blocks/primitives/wired_shift.hpp"
#include "blocks/figures/schematic.hpp"

#include <array>

namespace hwsim::schematics {

namespace angular {

using Vec3 = std::array<double, 3>;

/// What the software computes per span for Fig. 3.2 (thesis Fig. 3.1: arccos,
/// division and the geometry of H stay in software).
struct SpanSetup {
  double phi = 0;      ///< angle between N_a and N_b (radians)
  double dphi = 0;     ///< Δφ = φ/(m−1): the span includes both ends (the thesis's φ/m is half-open)
  double cos_beta = 0; ///< cos of H's angle to the great circle N_a N_b (negative if the antipodal foot is used)
  double psi = 0;      ///< arc from N_a to the foot of H on the circle, toward N_b; in [φ − π, π]
  bool degenerate = false; ///< N_a ∥ N_b: no circle, every pixel is N_a·H (φ = Δφ = ψ = 0)
};

/// The set-up of docs/THESIS.md §4.2.1: u = N_a×N_b/|N_a×N_b|, sin β = H·u,
/// F = H − (H·u)u, cos β = |F|, ψ = atan2(F·(u×N_a), F·N_a). Then
/// cos γ(t) = cos β · cos(ψ − tΔφ) = N(t)·H for the slerp normal N(t), exactly.
/// Cases the thesis leaves out:
///  - the foot outside the span (ψ < 0 or ψ > φ) needs nothing here (Fig. 3.2's
///    microprogram runs only a right or only a left part);
///  - ψ < φ − π would make some pixel's arc to the foot pass π (the PROM
///    holds [0, π]): the antipodal foot is used instead, ψ + π with −cos β,
///    since cos β·cos x = (−cos β)·cos(x − π);
///  - N_a ≈ N_b (sin φ < 1e−9): no circle; φ = Δφ = ψ = 0, cos β = N_a·H
///    (the error of ignoring φ is below 1e−9);
///  - N_a ≈ −N_b (φ ≈ π): the slerp itself is undefined; throws
///    std::invalid_argument.
/// `m` ≥ 2. The vectors need not be exactly unit: they are normalised first.
SpanSetup span_setup(const Vec3& na, const Vec3& nb, const Vec3& h, int m);

/// The slerp normal at t ∈ [0, 1] (the equal-angle interpolation the scheme models).
Vec3 slerp(const Vec3& na, const Vec3& nb, double t);

inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/// A random unit vector, and a random unit pair at angle `angle` (radians):
/// the sweeps' end normals.
Vec3 random_unit(Rng& rng);
std::pair<Vec3, Vec3> random_pair(Rng& rng, double angle);

} // namespace angular

class Fig3_2 final : public Schematic {
public:
  Fig3_2(Simulator& sim, const Params& p);
  static const Info& static_info();
  const Info& info() const override { return static_info(); }
  std::vector<PortSpec> ports() const override;
  void load(const Values& in) override;
  Values outputs() const override;
  Values reference(const Values& in) const override;
  microcode::Sequencer* sequencer() override { return &seq; }
  std::map<std::string, std::string> parameters() const override;
  std::vector<Values> sweep_inputs(std::size_t samples, std::uint64_t seed,
                                   const std::map<std::string, Range>& ranges) const override;
  std::vector<SweepDimension> sweep_dimensions() const override { return scalar_dimensions({"phi", "m"}); } // dphi, cos_beta, psi set up from the span
  std::vector<Table> sweep_analysis(std::size_t samples) override;

  static std::vector<microcode::ControlField> control_fields();
  static std::vector<microcode::StatusInput> status_inputs();

  /// Largest span (CT and the frame-buffer address are 10 bits).
  static constexpr int max_m = 1024;
  /// The PROM word for address `a`: the midrange of cos over the address
  /// cell [a·s, (a+1)·s) ∩ [0, π], s = 2^(2−addr_bits) rad, so truncating the
  /// angle to an address costs at most s/2 (it is the best constant per cell).
  static double prom_value(std::size_t a, int addr_bits);
  /// Words the PROM stores: addresses 0 … ⌊π/s⌋ (angles past π are outside the domain).
  static std::size_t prom_words(int addr_bits);
  /// Inputs for a span from end normals and H, through angular::span_setup.
  static Values inputs_for(const angular::Vec3& na, const angular::Vec3& nb, const angular::Vec3& h, int m);

private:
  int frac_;       // fraction bits of cos β and cos γ
  int addr_bits_;  // PROM address width
  int data_bits_;  // PROM data width
  int m_ = 0;      // span length of the last load

public:
  Signal dphi, cos_beta, psi, phi; // host input buses (angles in radians)
  Signal m1;                       // m − 1, from the host set-up (CT's load value for the right part)
  blocks::Constant zero;           // tie-off 0
  blocks::Constant one;            // tie-off 1
  blocks::Register rg1;            // RG1: Δφ
  blocks::Register rg2;            // RG2: cos β
  blocks::Adder sm;                // Sm: φ − ψ − 1 LSB (one's complement), and its sign: ψ ≥ φ
  blocks::Multiplexer ms;          // MS: PSm's load value, ψ (0) or φ − ψ (1)
  blocks::AccumulatingAdder psm;   // PSm: the angle ψ − tΔφ (left) or (φ − ψ) − kΔφ (right)
  blocks::WiredShift aw;           // the PROM address: the top bits of PSm below its sign
  blocks::Prom prom;               // PROM: cos of the angle
  blocks::Multiplier mul;          // MUL: cos β · cos(angle) = cos γ
  blocks::Counter ct;              // CT: the pixel address (up in the left part, down in the right)
  blocks::Comparator cmp;          // Cmp: CT = m − 1 (the last pixel of a left-only span)
  blocks::Multiplexer wg;          // WG: the write strobe, gated off while PSm is negative
  blocks::Sink fbx;                // FBx: frame-buffer write port, address bus
  blocks::Sink fbd;                // FBd: frame-buffer write port, data bus (cos γ)
  microcode::Sequencer seq;        // SEQ: uPC + CROM
};

} // namespace hwsim::schematics
