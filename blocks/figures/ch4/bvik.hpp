// BVIK, Fig. 4.10's colour-intensity block (intensyvnosti koloru): stage 2
// of the pipeline, ACC[x] ← (first light, pass 1 ? ambient : ACC[x]) +
// diffuse + specular, summed over lights in the line buffer ACC; on the last
// light the sums to 8 bits, into the frame buffer FB.
#pragma once

#include "blocks/figures/device.hpp"
#include "blocks/figures/trio.hpp"
#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/key_block.hpp"
#include "blocks/primitives/line_buffer.hpp"
#include "blocks/primitives/multi_operand_adder.hpp"
#include "blocks/primitives/multiplexer.hpp"
#include "blocks/primitives/multiplier.hpp"
#include "blocks/primitives/register.hpp"
#include "blocks/primitives/sink.hpp"

namespace hwsim::figures::subsystem {

class ColourIntensity final : public Module {
public:
  /// What stage 2 reads: the pins, the controls, the diffuse products of
  /// BVDS and stage 1 (BVSS).
  struct Nets {
    const Signal* clk = nullptr;
    const Signal* first = nullptr;   // the first light of the span (pin)
    const Signal* last = nullptr;    // the last light (pin)
    Signals3 ambient{};              // ka·I_a·ambient (pins)
    Signals3 diffuse{};              // BVDS's max(0, N·L)·kd·I_d
    const Signal* s0 = nullptr;      // stage 0's strobe
    const Signal* p2 = nullptr;      // P2: pass 2
    const Signal* emit = nullptr;    // EMIT
    const Signal* v1 = nullptr;      // BVSS: stage 1 holds a pixel
    const Signal* v2 = nullptr;      // BVSS: stage 2 holds a pixel
    const Signal* address = nullptr; // BVSS: stage 2's pixel address
    Signals3 specular{};             // BVSS: the specular terms
  };
  ColourIntensity(Module& parent, std::string name, const Nets& in, int frac);

  blocks::Constant zero;              // tie-off 0
  blocks::Constant one;               // tie-off 1
  blocks::Multiplexer mfs;            // MFS: the base is the ambient term (first light, pass 1)
  Trio<blocks::Register> rgd1;        // RGD1: the diffuse terms, stage 1 (cleared in pass 2)
  Trio<blocks::Register> rgd2;        // RGD2: the diffuse terms, stage 2
  Trio<blocks::LineBuffer> acc;       // ACC: the span's R, G, B sums
  Trio<blocks::Multiplexer> mb;       // MB: the base, ACC[x] or the ambient term
  Trio<blocks::MultiOperandAdder> sm; // Sm: base + diffuse + specular, saturating
  blocks::Constant k255;              // 255
  Trio<blocks::Multiplier> q8;        // Q8: the sum to 8 bits, min(255, round(255·I))
  blocks::KeyBlock ge1, ge2;          // GE1, GE2: FB's strobe = V2 ∧ EMIT ∧ LAST
  blocks::Sink fba;                   // FBA: frame-buffer write port, pixel address
  Trio<blocks::Sink> fb;              // FB: frame-buffer write port, R, G, B
};

} // namespace hwsim::figures::subsystem
