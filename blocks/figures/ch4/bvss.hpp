// BVSS, Fig. 4.10's specular-component block (spekuliarnoi skladovoi):
// stage 1 of the pixel pipeline — the R, G, B specular terms W·ks·I_s (the
// BRDF block's own MUL3–MUL5) registered with their pixel's address, or 0
// where this pass has no specular term.
#pragma once

#include "blocks/figures/device.hpp"
#include "blocks/figures/trio.hpp"
#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/key_block.hpp"
#include "blocks/primitives/register.hpp"
#include "blocks/primitives/wired_shift.hpp"

namespace hwsim::figures::subsystem {

class Specular final : public Module {
public:
  /// `s0`: stage 0's strobe; `ctx`: its pixel address; `w_ks`: BVBRDF's
  /// R, G, B products; `gate`: where the terms count (HL in one pass, pass 2's P2 in two).
  Specular(Module& parent, std::string name, const Signal& clk, const Signal& s0, const Signal& ctx, Signals3 w_ks,
           const Signal& gate, int frac);

  blocks::Constant one;        // tie-off 1
  blocks::Constant zero;       // tie-off 0
  blocks::Register v1;         // V1: stage 1 holds a pixel (the stage-0 strobe a clock later)
  blocks::Register adr1;       // ADR1: its address
  Trio<blocks::KeyBlock> gs;   // GS: W·ks·I_s, or 0 where this pass has no specular term
  Trio<blocks::WiredShift> sw; // SW: widened to ACC's format
  Trio<blocks::Register> rgs;  // RGS: the R, G, B specular terms
  blocks::Register ads;        // ADS: stage 2's pixel address
  blocks::Register v2;         // V2: stage 2 holds a pixel
};

} // namespace hwsim::figures::subsystem
