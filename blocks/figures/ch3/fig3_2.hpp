// Fig. 3.2 — cos γ = cos β · cos(ψ − tΔφ) along a span, one pixel a clock:
// accumulating adder PSm (subtract mode) steps the angle from the foot of H,
// a PROM of cosines and multiplier MUL form cos γ; the left part of the span
// runs from N_a until PSm's sign, the right part from N_b back toward the
// foot with the same sign stop. Microcoded (microcode/fig3_2.uc).

#pragma once

#include "blocks/figures/device.hpp"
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
#include "microcode/sequencer.hpp"

#include <array>

namespace hwsim::figures {

class Fig3_2 final : public Device {
public:
  struct Config {
    int frac = 16;              ///< fraction bits of cos β and cos γ
    int addr_bits = 14;         ///< PROM address width
    int data_bits = 18;         ///< PROM data width
    microcode::Program program; ///< assembled against the control word it declares
  };
  /// The angle words (Δφ, ψ, φ, PSm): s3.(F+10), radians.
  static Format angle_format(int frac) { return Format::s(frac + 13, frac + 10); }

  /// Largest span (CT and the frame-buffer address are 10 bits).
  static constexpr int max_m = 1024;
  /// The PROM word for address `a`: the midrange of cos over the address
  /// cell [a·s, (a+1)·s) ∩ [0, π], s = 2^(2−addr_bits) rad, so truncating the
  /// angle to an address costs at most s/2 (it is the best constant per cell).
  static double prom_value(std::size_t a, int addr_bits);
  /// Words the PROM stores: addresses 0 … ⌊π/s⌋ (angles past π are outside the domain).
  static std::size_t prom_words(int addr_bits);

  /// Alone, on its own pins.
  Fig3_2(Simulator& sim, std::string name, const Config& c) : Fig3_2(sim, std::move(name), nullptr, c) {}
  /// Inside `parent` (Fig. 4.10's BVcos) on its clock, its pins kept; the
  /// parent starts it through start_on().
  Fig3_2(Module& parent, std::string name, const Signal& clk, const Config& c)
      : Fig3_2(parent, std::move(name), &clk, c) {}
  /// The start of the program (inside a parent).
  void start_on(const Signal& go) { seq.start(go); }

private:
  template <class Place> Fig3_2(Place& place, std::string name, const Signal* clk, const Config& c);
  int frac_, addr_bits_, data_bits_;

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

} // namespace hwsim::figures
