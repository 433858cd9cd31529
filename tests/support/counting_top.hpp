// Test tops whose blocks run free on the clock. ClockedTop is a top with a
// clock; TiedTop adds the two constants a block's unused controls are tied
// to, and wires a register or a counter to run on every rising edge. CountingTop is
// a free-running counter as a whole netlist: the top's clock into a Counter
// counting up from 0 on every rising edge, every other control tied. Its
// signals in declaration order (a VCD's identifier order): top.clk, then the
// children in construction order — CLKGEN (no signals, no scope), ONE.y,
// ZERO.y, LD.y, CT.q, CT.tc.
#pragma once

#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/counter.hpp"
#include "blocks/primitives/register.hpp"
#include "hwsim/core/clock.hpp"

namespace hwsim::testing {

struct ClockedTop : Module {
  Signal clk{*this, "clk", Format::bit()};
  Clock gen{*this, clk}; // period 10000 ps: rises at 5000 + k·10000
  explicit ClockedTop(Simulator& s) : Module(s, "top") {}
};

struct TiedTop : ClockedTop {
  blocks::Constant one{*this, "ONE", Format::bit(), 1};
  blocks::Constant zero{*this, "ZERO", Format::bit(), 0};
  explicit TiedTop(Simulator& s) : ClockedTop(s) {}

  // r loads its d on every rising edge of clk: en = 1, clr = 0.
  void every_edge(blocks::Register& r) {
    r.clk(clk);
    r.en(one.y);
    r.clr(zero.y);
  }
  // ct counts up on every rising edge of clk: en = up = 1, load = clr = 0;
  // its parallel-load input reads `ld` (declared, never loaded).
  void count_up(blocks::Counter& ct, const Signal& ld) {
    ct.clk(clk);
    ct.ld(ld);
    ct.load(zero.y);
    ct.clr(zero.y);
    ct.en(one.y);
    ct.up(one.y);
  }
};

struct CountingTop : TiedTop {
  blocks::Constant ld;
  blocks::Counter ct;
  CountingTop(Simulator& s, int bits) : TiedTop(s), ld(*this, "LD", Format::u(bits, 0), 0), ct(*this, "CT", bits) {
    count_up(ct, ld.y);
  }
};

} // namespace hwsim::testing
