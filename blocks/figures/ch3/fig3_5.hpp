// Fig. 3.5 — diffuse intensity along a span by the spherical-angular
// recurrence I(t+1) = 2I(t)·cos θ − I(t−1), θ = φ/(m−1): registers RG1–RG3,
// multiplier MUL, adder Sm, the ×2 a wired shift, counter CT loaded with
// m − 2 whose terminal count Kin ends the span. The recurrence is linear, so
// the same block computes N·H (or any dot product of the slerp normal with a
// constant vector) from its first two values. Microcoded (microcode/fig3_5.uc).
#pragma once

#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/counter.hpp"
#include "blocks/primitives/multiplexer.hpp"
#include "blocks/primitives/multiplier.hpp"
#include "blocks/primitives/register.hpp"
#include "blocks/primitives/sink.hpp"
#include "blocks/primitives/wired_shift.hpp"
#include "blocks/figures/schematic.hpp"

#include <array>

namespace hwsim::schematics {

class Fig3_5 final : public Schematic {
public:
  Fig3_5(Simulator& sim, const Params& p);
  static const Info& static_info();
  const Info& info() const override { return static_info(); }
  std::vector<PortSpec> ports() const override;
  void load(const Values& in) override;
  Values outputs() const override;
  Values reference(const Values& in) const override;
  microcode::Sequencer* sequencer() override { return &seq; }
  std::map<std::string, std::string> parameters() const override;
  std::pair<std::string, std::vector<std::string>> sweep_variants() const override {
    return {"cos", {"exact", "thesis"}};
  }
  std::vector<Values> sweep_inputs(std::size_t samples, std::uint64_t seed,
                                   const std::map<std::string, Range>& ranges) const override;
  std::vector<SweepDimension> sweep_dimensions() const override;
  std::vector<Table> sweep_analysis(std::size_t samples) override;

  static std::vector<microcode::ControlField> control_fields();
  static std::vector<microcode::StatusInput> status_inputs();

  static constexpr int max_m = 1024;
  /// The thesis's cos(φ/m) ≈ (cos φ − 1)/m² + 1, with m − 1 for m (a span
  /// with both ends has m − 1 steps): the host's set-up for cos=thesis.
  static double thesis_cos(double phi, int m);
  /// The exact solution of x(t+1) = 2c·x(t) − x(t−1) through x(0) = i0,
  /// x(1) = i1 (|c| ≤ 1): i0·cos(tθ) + (i1 − c·i0)·sin(tθ)/sin θ, θ = acos c.
  static double closed_form(double i0, double i1, double c, int t);
  /// Inputs for a span of N·V, V a constant unit vector (L or H), from its end
  /// normals: i0 = N_a·V, i1 = N(1/(m−1))·V on the slerp, and the step's
  /// cosine (cos=exact) or φ (cos=thesis).
  static Values inputs_for(const std::array<double, 3>& na, const std::array<double, 3>& nb,
                           const std::array<double, 3>& v, int m, bool thesis);
  bool thesis() const { return thesis_; }

private:
  int frac_;
  bool thesis_;
  int m_ = 0;

public:
  Signal i0, i1;               // host input buses: I(0), I(1)
  Signal cos_bus;              // host input bus: cos θ (exact, or the thesis's approximation)
  Signal m2;                   // m − 2, from the host set-up (CT's load value)
  blocks::Constant zero;       // tie-off 0
  blocks::Constant one;        // tie-off 1
  blocks::Multiplexer ms1;     // MS1: RG1's input, RG3 (0) or I(0) (1)
  blocks::Multiplexer ms3;     // MS3: RG3's input, Sm (0) or I(1) (1)
  blocks::Register rg1;        // RG1: I(t−1)
  blocks::Register rg2;        // RG2: cos θ
  blocks::Register rg3;        // RG3: I(t)
  blocks::WiredShift x2;       // 2·I(t), by wiring
  blocks::Multiplier mul;      // MUL: 2I(t)·cos θ
  blocks::Adder sm;            // Sm: 2I(t)·cos θ − I(t−1) = I(t+1)
  blocks::Counter ct;          // CT: pixels left to compute; tc is Kin
  blocks::Sink fb;             // FB: frame-buffer write port (I(t−1) from RG1, one pixel a clock)
  microcode::Sequencer seq;    // SEQ: uPC + CROM
};

} // namespace hwsim::schematics
