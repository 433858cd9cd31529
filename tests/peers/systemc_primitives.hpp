// The primitives of blocks/*.hpp as SystemC modules, written the way a
// SystemC user writes RTL: SC_METHODs over sc_signal ports, sc_uint words,
// registers sensitive to clk.pos(). Bit-exact to hwsim's primitives.
#pragma once

#include "tests/peers/peer_common.hpp"

#include <systemc.h>

namespace hwsim::peers::sc {

template <int W> using word = sc_dt::sc_uint<W>;

// RG: load enable, synchronous clear.
template <int W> struct Register : sc_module {
  sc_in<bool> clk, en, clr;
  sc_in<word<W>> d;
  sc_out<word<W>> q;
  SC_HAS_PROCESS(Register);
  explicit Register(sc_module_name n) : sc_module(n) {
    SC_METHOD(tick);
    sensitive << clk.pos();
    dont_initialize();
  }
  void tick() {
    if (clr.read()) q.write(0);
    else if (en.read()) q.write(d.read());
  }
};

// Sm: a + (b ^ sub) + cin on W bits, wrapping or saturating (signed range).
template <int W, bool Sat> struct Adder : sc_module {
  sc_in<word<W>> a, b;
  sc_in<bool> sub, cin;
  sc_out<word<W>> sum;
  sc_out<bool> sign;
  SC_HAS_PROCESS(Adder);
  explicit Adder(sc_module_name n) : sc_module(n) {
    SC_METHOD(eval);
    sensitive << a << b << sub << cin;
  }
  void eval() {
    const std::uint64_t mask = (std::uint64_t{1} << W) - 1;
    std::uint64_t s;
    if (Sat) {
      const std::int64_t x = sext(a.read().to_uint64(), W), y = sext(b.read().to_uint64(), W);
      const std::int64_t e = x + (sub.read() ? -y - 1 : y) + (cin.read() ? 1 : 0);
      s = static_cast<std::uint64_t>(clamp(e, -(std::int64_t{1} << (W - 1)), (std::int64_t{1} << (W - 1)) - 1)) & mask;
    } else {
      const std::uint64_t y = b.read().to_uint64();
      s = (a.read().to_uint64() + (sub.read() ? ~y : y) + (cin.read() ? 1 : 0)) & mask;
    }
    sum.write(s);
    sign.write((s >> (W - 1)) & 1);
  }
};

// PSm: accumulating adder (wrap); load wins over en; sub is q + ~d + 1.
template <int W> struct AccumulatingAdder : sc_module {
  sc_in<bool> clk, load, en, sub;
  sc_in<word<W>> d, ld;
  sc_out<word<W>> q;
  sc_out<bool> sign;
  SC_HAS_PROCESS(AccumulatingAdder);
  explicit AccumulatingAdder(sc_module_name n) : sc_module(n) {
    SC_METHOD(tick);
    sensitive << clk.pos();
    dont_initialize();
  }
  void tick() {
    const std::uint64_t mask = (std::uint64_t{1} << W) - 1;
    std::uint64_t next;
    if (load.read()) next = ld.read().to_uint64();
    else if (en.read()) {
      const bool s = sub.read();
      const std::uint64_t y = d.read().to_uint64();
      next = (q.read().to_uint64() + (s ? ~y : y) + (s ? 1 : 0)) & mask;
    } else return;
    q.write(next);
    sign.write((next >> (W - 1)) & 1);
  }
};

// CT: counter with clear, load, enable, up/down; tc (Kin) combinational.
template <int W> struct Counter : sc_module {
  sc_in<bool> clk, load, clr, en, up;
  sc_in<word<W>> ld;
  sc_out<word<W>> q;
  sc_out<bool> tc;
  SC_HAS_PROCESS(Counter);
  explicit Counter(sc_module_name n) : sc_module(n) {
    SC_METHOD(tick);
    sensitive << clk.pos();
    dont_initialize();
    SC_METHOD(terminal);
    sensitive << q << up;
  }
  void tick() {
    if (clr.read()) q.write(0);
    else if (load.read()) q.write(ld.read());
    else if (en.read()) q.write(up.read() ? q.read() + 1 : q.read() - 1);
  }
  void terminal() {
    const std::uint64_t v = q.read().to_uint64();
    tc.write(up.read() ? v == (std::uint64_t{1} << W) - 1 : v == 0);
  }
};

// PROM: 2^AW words (an image from gen_roms).
template <int AW, int DW> struct Prom : sc_module {
  sc_in<word<AW>> addr;
  sc_out<word<DW>> data;
  std::vector<std::uint64_t> words;
  SC_HAS_PROCESS(Prom);
  Prom(sc_module_name n, std::vector<std::uint64_t> image) : sc_module(n), words(std::move(image)) {
    SC_METHOD(eval);
    sensitive << addr;
  }
  void eval() { data.write(words[addr.read().to_uint64()]); }
};

// MUL: the full product, S fraction bits dropped (round half even, or
// truncate), saturated into W bits (signed or unsigned range).
template <int AW, bool AS, int BW, bool BS, int S, bool Rne, int W, bool OS> struct Multiplier : sc_module {
  sc_in<word<AW>> a;
  sc_in<word<BW>> b;
  sc_out<word<W>> p;
  SC_HAS_PROCESS(Multiplier);
  explicit Multiplier(sc_module_name n) : sc_module(n) {
    SC_METHOD(eval);
    sensitive << a << b;
  }
  void eval() {
    const std::int64_t x = AS ? sext(a.read().to_uint64(), AW) : static_cast<std::int64_t>(a.read().to_uint64());
    const std::int64_t y = BS ? sext(b.read().to_uint64(), BW) : static_cast<std::int64_t>(b.read().to_uint64());
    const std::int64_t prod = x * y;
    const std::int64_t q = Rne ? round_half_even(prod, S) : prod >> S;
    const std::int64_t lo = OS ? -(std::int64_t{1} << (W - 1)) : 0;
    const std::int64_t hi = OS ? (std::int64_t{1} << (W - 1)) - 1 : (std::int64_t{1} << W) - 1;
    p.write(static_cast<std::uint64_t>(clamp(q, lo, hi)) & ((std::uint64_t{1} << W) - 1));
  }
};

// SEQ: uPC + CROM + decode (microcode/sequencer.cpp). Control word, LSB
// first: NF one-bit fields | SW select | TW target | done.
template <int AW, int NF, int SW, int TW, int NS> struct Sequencer : sc_module {
  static constexpr int WW = NF + SW + TW + 1;
  sc_in<bool> clk, start;
  sc_in<bool> status[NS > 0 ? NS : 1];
  sc_out<bool> ctl[NF];
  sc_signal<word<AW>> addr{"addr"}, upc{"uPC"};
  sc_signal<word<WW>> data{"data"};
  sc_signal<bool> busy{"busy"}, done{"done"};
  Prom<AW, WW> crom;
  SC_HAS_PROCESS(Sequencer);
  Sequencer(sc_module_name n, std::vector<std::uint64_t> image) : sc_module(n), crom("CROM", std::move(image)) {
    crom.addr(addr);
    crom.data(data);
    SC_METHOD(decode);
    sensitive << data << busy << start << upc;
    SC_METHOD(tick);
    sensitive << clk.pos();
    dont_initialize();
  }
  void decode() {
    addr.write(busy.read() ? upc.read() : word<AW>(0));
    const bool active = busy.read() || start.read();
    const std::uint64_t w = data.read().to_uint64();
    for (int i = 0; i < NF; ++i) ctl[i].write(active && ((w >> i) & 1));
  }
  void tick() {
    if (!busy.read() && !start.read()) return;
    const std::uint64_t w = data.read().to_uint64();
    if ((w >> (WW - 1)) & 1) {
      busy.write(false);
      done.write(true);
      upc.write(0);
      return;
    }
    const std::uint64_t sel = (w >> NF) & ((1u << SW) - 1);
    bool taken = sel == 1;
    if (sel >= 2 && (sel - 2) / 2 < static_cast<std::uint64_t>(NS)) {
      const bool s = status[(sel - 2) / 2].read();
      taken = (sel & 1) ? !s : s;
    }
    const std::uint64_t here = busy.read() ? upc.read().to_uint64() : 0;
    upc.write(taken ? (w >> (NF + SW)) & ((1u << TW) - 1) : (here + 1) & ((1u << AW) - 1));
    busy.write(true);
    done.write(false);
  }
};

// CMP: y = holds(a, b) on the two W-bit words, combinational.
template <int W, bool (*Holds)(std::uint64_t, std::uint64_t)> struct Comparator : sc_module {
  sc_in<word<W>> a, b;
  sc_out<bool> y;
  SC_HAS_PROCESS(Comparator);
  explicit Comparator(sc_module_name n) : sc_module(n) {
    SC_METHOD(eval);
    sensitive << a << b;
  }
  void eval() { y.write(Holds(a.read().to_uint64(), b.read().to_uint64())); }
};

/// A SystemC peer's sc_main: its arguments, a 10 ns clock into a
/// `Testbench(name, roms, clocks)`, elaborated outside the timing, then run
/// to the testbench's sc_stop() timed, and reported with `pixels(tb)`.
template <class Testbench, class Pixels> int systemc_main(int argc, char** argv, Pixels pixels) {
  const Args a = parse_args(argc, argv);
  if (!a.vcd.empty()) fail("the SystemC peer does not trace");
  sc_clock clk("clk", sc_time(10, SC_NS), 0.5, sc_time(5, SC_NS), true);
  Testbench tb("tb", a.roms, a.clocks);
  tb.clk(clk);
  sc_start(SC_ZERO_TIME); // elaboration and initialisation, outside the timing
  const Stopwatch t0;
  sc_start();
  const double wall = t0.wall(), cpu = t0.cpu();
  report(tb.clocks, pixels(tb), tb.h.h, wall, cpu);
  return 0;
}

} // namespace hwsim::peers::sc
