// BVcos, Fig. 4.10's cos γ block: cos γ per pixel — N·H by Fig. 2.4 (the
// normal path), Phong's R·V = 2(N·L)(N·V) − L·V, or Fig. 3.2 (the angular
// method) — straight into BVBRDF (one pass), or through the line buffer CGB
// (the angular method's out-of-order cos γ, cos^n's several clocks a pixel:
// two passes); max(0, ·) at its output.
#pragma once

#include "blocks/figures/ch2/fig2_4.hpp"
#include "blocks/figures/ch3/fig3_2.hpp"
#include "blocks/figures/ch3/fig3_5.hpp"
#include "blocks/figures/ch4/methods.hpp"
#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/comparator.hpp"
#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/key_block.hpp"
#include "blocks/primitives/line_buffer.hpp"
#include "blocks/primitives/multiplexer.hpp"
#include "blocks/primitives/multiplier.hpp"
#include "blocks/primitives/wired_shift.hpp"

#include <memory>

namespace hwsim::figures::subsystem {

class CosGamma final : public Module {
public:
  /// The nets BVcos reads that exist when it is built (Fig. 4.10's pins and
  /// controls, BVNT's normals, BVN's L and H); nullptr where the method has none.
  struct Nets {
    const Signal* clk = nullptr;
    Signals3 n{}, l{}, h{}, v{};       // N (BVNT), L, H (BVN), V (pins): the normal path
    const Signal* lv = nullptr;        // L·V (a pin): the angular method with Phong
    const Signal* ctx = nullptr;       // CTX: stage 0's pixel address (CGB's)
    const Signal* hl = nullptr;        // BVNV's HL
    const Signal* cos_start = nullptr; // COS.start: Fig. 3.2's start (through GC)
    const Signal* np_start = nullptr;  // NP.start: the recurrence's (Phong, angular)
    const Signal* one = nullptr;       // a tie to 1
  };
  /// `ndotl`: the format of BVDS's N·L (Phong's X2 doubles it).
  CosGamma(Module& parent, std::string name, const Nets& in, Method method, Brdf brdf, int frac,
           const Fig3_2::Config& angle, const Fig3_5::Config& recurrence, Format ndotl);

  /// Phong: X2 ← BVDS's N·L (built after BVcos).
  void diffuse(const Signal& ndotl);
  /// Two passes without Fig. 3.2: CGB writes cos γ on the stream's strobe VS.
  void strobe(const Signal& vs);
  /// max(0, cos γ), BVBRDF's input.
  const Signal& out() const { return clc->y; }

  std::unique_ptr<Fig2_4> dot;              // DOTNH: N·H (normal path, not Phong)
  std::unique_ptr<Fig2_4> dotv, dotlv;      // DOTV, DOTLV: N·V, L·V (normal path, Phong)
  std::unique_ptr<Fig3_2> f32;              // fig3_2: cos γ (angular, not Phong)
  std::unique_ptr<Fig3_5> f35;              // fig3_5: N·V by the recurrence (angular, Phong)
  std::unique_ptr<blocks::WiredShift> x2;   // X2: 2·N·L by wiring (Phong)
  std::unique_ptr<blocks::Multiplier> mul;  // MUL: 2(N·L)(N·V) (Phong)
  std::unique_ptr<blocks::Adder> sm;        // Sm: R·V = 2(N·L)(N·V) − L·V (Phong)
  std::unique_ptr<blocks::KeyBlock> gc;     // GC: Fig. 3.2's start, closed without a highlight
  std::unique_ptr<blocks::Multiplexer> mcd; // MCD: Fig. 3.2's done, or 1 when it was not started
  std::unique_ptr<blocks::WiredShift> adw;  // ADW: Fig. 3.2's 10-bit pixel address on CGB's 8 wires
  std::unique_ptr<blocks::KeyBlock> gw;     // GW: CGB's write strobe, closed without a highlight
  std::unique_ptr<blocks::LineBuffer> cgb;  // CGB: cos γ of every pixel of the span (two passes)
  std::unique_ptr<blocks::Constant> cz;     // the 0 word
  std::unique_ptr<blocks::Comparator> cmpc; // CMPC: cos γ < 0
  std::unique_ptr<blocks::Multiplexer> clc; // CLC: max(0, cos γ), BVBRDF's input
};

} // namespace hwsim::figures::subsystem
