// Fig. 2.4 — the dot product of two vectors, cos ψ for unit ones: three
// multipliers (a_i·b_i, rounded half-even) and the saturating adder Sm.
// Combinational. Alone (its bench's device) it holds a and b in pins ax…bz;
// inside another figure (Figs. 2.6, 4.10) it multiplies the parent's nets.
#pragma once

#include "blocks/figures/device.hpp"
#include "blocks/figures/trio.hpp"
#include "blocks/primitives/multi_operand_adder.hpp"
#include "blocks/primitives/multiplier.hpp"

#include <array>
#include <memory>

namespace hwsim::figures {

class Fig2_4 final : public Device {
public:
  /// How the three multipliers are labelled: MUL1–MUL3 as the figure draws
  /// them, or one vector block MUL.x–z as Fig. 4.10's blocks label theirs.
  enum class Labels : std::uint8_t { figure, vector };

  /// At the top of `sim`: a and b are its pins, in s2.F (F = frac), and so
  /// is the sum.
  Fig2_4(Simulator& sim, std::string name, int frac);
  /// Inside `parent`: a_i·b_i rounded half-even to `fprod`, their sum in it.
  Fig2_4(Module& parent, std::string name, const Signal& clk, Signals3 a, Signals3 b, Format fprod,
         Labels labels = Labels::figure);

  const Signal& dot() const { return sm->sum; }
  blocks::Multiplier& mul(std::size_t i) const { return trio_ ? (*trio_)[i] : *muls_[i]; }

  std::array<std::unique_ptr<Signal>, 3> a, b; // the pins ax…az, bx…bz (alone only)

private:
  void build(Signals3 a, Signals3 b, Format fprod, Labels labels);
  std::unique_ptr<Trio<blocks::Multiplier>> trio_;          // MUL.x–z
  std::array<std::unique_ptr<blocks::Multiplier>, 3> muls_; // MUL1–MUL3

public:
  std::unique_ptr<blocks::MultiOperandAdder> sm; // Sm: Σ of the three products
};

} // namespace hwsim::figures
