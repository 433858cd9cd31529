// Fig. 2.8 — the G, P, Q block of quadratic interpolation (docs/THESIS.md §3.3.4):
// G = 2N_l + 2N_p − 4N_c, P = 4N_c − N_p − 3N_l, Q = N_l, with adders and
// wired shifts only. Combinational.
//
// Scalar per component: the thesis's blocks work on "a component of G", so a
// lane (GpqLane) is one component's adders, and the vector device is three
// lanes X, Y, Z.
//
// Adders: the figure's legible labels are Sm1…Sm6, but the two printed
// formulas need only five two-operand adders (G has three terms, two adders;
// P four terms, three adders; four with Sm1 shared, as P = (N_p − N_l) − G
// would allow). The OCR does not show where a sixth sits, so the lane has
// Sm1…Sm5, each forming one printed term; nothing of the figure's function
// is missing.
#pragma once

#include "blocks/figures/device.hpp"
#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/wired_shift.hpp"

#include <array>

#include <array>

namespace hwsim::figures {

/// One component of Fig. 2.8. Inputs are s2.Y words (their fractions may
/// differ; wiring puts them on the sums' common binary point X = the largest
/// fraction). Every sum is s5.X: |G|, |P| < 16 for any inputs in [−2, 2), so
/// the adders are exact — no rounding, no overflow.
class GpqLane final : public Module {
public:
  GpqLane(Module& parent, std::string name, const Signal& nl, const Signal& np, const Signal& nc);

  const Signal& g() const { return sm2.sum; }
  const Signal& p() const { return sm5.sum; }
  const Signal& q() const { return wl.y; }
  static Format sum_format(int frac) { return Format::s(5 + frac, frac); }

  blocks::Constant zero, one; // tie-offs
  blocks::WiredShift wl;      // N_l on the sums' bus (Q)
  blocks::WiredShift w2l;     // 2N_l (the figure's "2N")
  blocks::WiredShift wp;      // N_p on the sums' bus (the figure's "N_ip")
  blocks::WiredShift w4c;     // 4N_c
  blocks::Adder sm1;          // N_l + N_p
  blocks::WiredShift w2s;     // 2(N_l + N_p)
  blocks::Adder sm2;          // G = 2(N_l + N_p) − 4N_c
  blocks::Adder sm3;          // 3N_l = N_l + 2N_l
  blocks::Adder sm4;          // N_p + 3N_l
  blocks::Adder sm5;          // P = 4N_c − (N_p + 3N_l)
};

/// The vector device: lanes X, Y, Z.
class GpqBlock final : public Module {
public:
  GpqBlock(Module& parent, std::string name, std::array<const Signal*, 3> nl, std::array<const Signal*, 3> np,
           std::array<const Signal*, 3> nc)
      : Module(parent, std::move(name)), x(*this, "X", *nl[0], *np[0], *nc[0]), y(*this, "Y", *nl[1], *np[1], *nc[1]),
        z(*this, "Z", *nl[2], *np[2], *nc[2]) {}
  const GpqLane& lane(int i) const { return i == 0 ? x : i == 1 ? y : z; }
  GpqLane x, y, z;
};

/// The figure alone: N_l, N_p, N_c held by the host (s2.F), lanes X, Y, Z.
class Fig2_8 final : public Device {
public:
  Fig2_8(Simulator& sim, std::string name, int frac);

  Signal nax, nay, naz; // N_l
  Signal nbx, nby, nbz; // N_p
  Signal ncx, ncy, ncz; // N_c
  GpqBlock gpq;         // GPQ: lanes X, Y, Z
};

} // namespace hwsim::figures
