// Fig. 3.5 — diffuse intensity along a span by the spherical-angular
// recurrence I(t+1) = 2I(t)·cos θ − I(t−1), θ = φ/(m−1): registers RG1–RG3,
// multiplier MUL, adder Sm, the ×2 a wired shift, counter CT loaded with
// m − 2 whose terminal count Kin ends the span. The recurrence is linear, so
// the same block computes N·H (or any dot product of the slerp normal with a
// constant vector) from its first two values. Microcoded (microcode/fig3_5.uc).
#pragma once

#include "blocks/figures/device.hpp"
#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/counter.hpp"
#include "blocks/primitives/multiplexer.hpp"
#include "blocks/primitives/multiplier.hpp"
#include "blocks/primitives/register.hpp"
#include "blocks/primitives/sink.hpp"
#include "blocks/primitives/wired_shift.hpp"
#include "microcode/sequencer.hpp"

#include <array>

namespace hwsim::figures {

class Fig3_5 final : public Device {
public:
  struct Config {
    int frac = 29;              ///< F (see fig3_5.cpp: why 29)
    microcode::Program program; ///< assembled against the control word it declares
  };
  static constexpr int max_m = 1024;
  /// The intensities' word, s3.F, and cos θ's, u1.F.
  static Format value_format(int f) { return Format::s(f + 3, f); }
  static Format cos_format(int f) { return Format::u(f + 1, f); }

  /// Alone, on its own pins.
  Fig3_5(Simulator& sim, std::string name, const Config& c) : Fig3_5(sim, std::move(name), nullptr, nullptr, c) {}
  /// Inside `parent` (Fig. 4.10's BVDS, BVcos) on its clock and start, its pins kept.
  Fig3_5(Module& parent, std::string name, const Signal& clk, const Signal& start, const Config& c)
      : Fig3_5(parent, std::move(name), &clk, &start, c) {}

private:
  template <class Place>
  Fig3_5(Place& place, std::string name, const Signal* clk, const Signal* start, const Config& c);
  int frac_;

public:
  Signal i0, i1;            // host input buses: I(0), I(1)
  Signal cos_bus;           // host input bus: cos θ (exact, or the thesis's approximation)
  Signal m2;                // m − 2, from the host set-up (CT's load value)
  blocks::Constant zero;    // tie-off 0
  blocks::Constant one;     // tie-off 1
  blocks::Multiplexer ms1;  // MS1: RG1's input, RG3 (0) or I(0) (1)
  blocks::Multiplexer ms3;  // MS3: RG3's input, Sm (0) or I(1) (1)
  blocks::Register rg1;     // RG1: I(t−1)
  blocks::Register rg2;     // RG2: cos θ
  blocks::Register rg3;     // RG3: I(t)
  blocks::WiredShift x2;    // 2·I(t), by wiring
  blocks::Multiplier mul;   // MUL: 2I(t)·cos θ
  blocks::Adder sm;         // Sm: 2I(t)·cos θ − I(t−1) = I(t+1)
  blocks::Counter ct;       // CT: pixels left to compute; tc is Kin
  blocks::Sink fb;          // FB: frame-buffer write port (I(t−1) from RG1, one pixel a clock)
  microcode::Sequencer seq; // SEQ: uPC + CROM
};

} // namespace hwsim::figures
