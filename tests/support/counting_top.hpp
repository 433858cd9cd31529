// A free-running counter as a whole netlist: the top's clock into a Counter
// counting up from 0 on every rising edge, every other control tied. The
// signals in declaration order (a VCD's identifier order): top.clk, then
// the children in construction order — CLKGEN (no signals, no scope),
// ONE.y, ZERO.y, LD.y, CT.q, CT.tc.
#pragma once

#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/counter.hpp"
#include "hwsim/core/clock.hpp"

namespace hwsim::testing {

struct CountingTop : Module {
  Signal clk{*this, "clk", Format::bit()};
  Clock gen{*this, clk}; // period 10000 ps: rises at 5000 + k·10000
  blocks::Constant one{*this, "ONE", Format::bit(), 1};
  blocks::Constant zero{*this, "ZERO", Format::bit(), 0};
  blocks::Constant ld;
  blocks::Counter ct;
  CountingTop(Simulator& s, int bits)
      : Module(s, "top"), ld(*this, "LD", Format::u(bits, 0), 0), ct(*this, "CT", bits) {
    ct.clk(clk);
    ct.ld(ld.y);
    ct.load(zero.y);
    ct.clr(zero.y);
    ct.en(one.y);
    ct.up(one.y);
  }
};

} // namespace hwsim::testing
