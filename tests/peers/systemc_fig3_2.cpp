// Fig. 3.2 in SystemC 2.3: one module per component of
// blocks/figures/ch3/fig3_2.cpp, wired by sc_signals, clocked by an sc_clock
// (10 ns, first rising edge at 5 ns). The testbench is two SC_METHODs: the
// frame buffer's port samples on the rising edge (the values before it), and
// on the falling edge the host side counts the clock and loads the next span.
#include "tests/peers/systemc_primitives.hpp"

using namespace hwsim::peers;
using namespace hwsim::peers::sc;

namespace {

// AW: the PROM address, bits 27…14 of PSm (a truncating wired shift).
struct AddressWires : sc_module {
  sc_in<word<29>> x;
  sc_out<word<14>> y;
  SC_HAS_PROCESS(AddressWires);
  explicit AddressWires(sc_module_name n) : sc_module(n) {
    SC_METHOD(eval);
    sensitive << x;
  }
  void eval() { y.write(x.read().range(27, 14)); }
};

struct Mux2 : sc_module { // MS
  sc_in<word<29>> in0, in1;
  sc_in<bool> sel;
  sc_out<word<29>> y;
  SC_HAS_PROCESS(Mux2);
  explicit Mux2(sc_module_name n) : sc_module(n) {
    SC_METHOD(eval);
    sensitive << in0 << in1 << sel;
  }
  void eval() { y.write(sel.read() ? in1.read() : in0.read()); }
};

struct WriteGate : sc_module { // WG: WE, or 0 while PSm is negative
  sc_in<bool> we, sign;
  sc_out<bool> y;
  SC_HAS_PROCESS(WriteGate);
  explicit WriteGate(sc_module_name n) : sc_module(n) {
    SC_METHOD(eval);
    sensitive << we << sign;
  }
  void eval() { y.write(sign.read() ? false : we.read()); }
};

// Cmp: CT = m − 1.
bool equal_words(std::uint64_t a, std::uint64_t b) { return a == b; }

struct Fig3_2 : sc_module {
  sc_in<bool> clk, start;
  sc_in<word<29>> dphi, psi, phi;
  sc_in<word<18>> cos_beta;
  sc_in<word<10>> m1;

  sc_signal<bool> zero{"zero", false}, one{"one", true};
  sc_signal<bool> ctl[9];
  sc_signal<word<29>> rg1_q{"RG1_q"}, sm_sum{"Sm_sum"}, ms_y{"MS_y"}, psm_q{"PSm_q"};
  sc_signal<word<18>> rg2_q{"RG2_q"}, prom_data{"PROM_data"}, mul_p{"MUL_p"};
  sc_signal<word<14>> aw_y{"AW_y"};
  sc_signal<word<10>> ct_q{"CT_q"};
  sc_signal<bool> sm_sign{"Sm_sign"}, psm_sign{"PSm_sign"}, ct_tc{"CT_tc"}, cmp_eq{"Cmp_eq"}, wg_y{"WG_y"};

  Register<29> rg1{"RG1"};
  Register<18> rg2{"RG2"};
  Adder<29, false> sm{"Sm"};
  Mux2 ms{"MS"};
  AccumulatingAdder<29> psm{"PSm"};
  AddressWires aw{"AW"};
  Prom<14, 18> prom;
  Multiplier<18, true, 18, true, 16, true, 18, true> mul{"MUL"};
  Counter<10> ct{"CT"};
  Comparator<10, equal_words> cmp{"Cmp"};
  WriteGate wg{"WG"};
  Sequencer<4, 9, 4, 4, 4> seq;

  Fig3_2(sc_module_name n, const std::string& roms)
      : sc_module(n), prom("PROM", load_image(roms + "/fig3_2_prom.hex", 1 << 14)),
        seq("SEQ", load_image(roms + "/fig3_2_crom.hex", 16)) {
    for (int i = 0; i < 9; ++i) seq.ctl[i](ctl[i]);
    // clang-format off
    seq.clk(clk); seq.start(start);
    seq.status[0](psm_sign); seq.status[1](sm_sign); seq.status[2](ct_tc); seq.status[3](cmp_eq);
    rg1.clk(clk); rg1.en(ctl[0]); rg1.clr(zero); rg1.d(dphi); rg1.q(rg1_q);
    rg2.clk(clk); rg2.en(ctl[1]); rg2.clr(zero); rg2.d(cos_beta); rg2.q(rg2_q);
    sm.a(phi); sm.b(psi); sm.sub(one); sm.cin(zero); sm.sum(sm_sum); sm.sign(sm_sign);
    ms.in0(psi); ms.in1(sm_sum); ms.sel(ctl[2]); ms.y(ms_y);
    psm.clk(clk); psm.d(rg1_q); psm.ld(ms_y); psm.load(ctl[3]); psm.en(ctl[4]); psm.sub(one);
    psm.q(psm_q); psm.sign(psm_sign);
    aw.x(psm_q); aw.y(aw_y);
    prom.addr(aw_y); prom.data(prom_data);
    mul.a(rg2_q); mul.b(prom_data); mul.p(mul_p);
    wg.we(ctl[8]); wg.sign(psm_sign); wg.y(wg_y);
    ct.clk(clk); ct.ld(m1); ct.load(ctl[6]); ct.clr(ctl[5]); ct.en(wg_y); ct.up(ctl[7]); ct.q(ct_q); ct.tc(ct_tc);
    cmp.a(ct_q); cmp.b(m1); cmp.y(cmp_eq);
    // clang-format on
  }
};

struct Testbench : sc_module {
  sc_in<bool> clk;
  sc_signal<bool> start{"start"};
  sc_signal<word<29>> dphi{"dphi"}, psi{"psi"}, phi{"phi"};
  sc_signal<word<18>> cos_beta{"cos_beta"};
  sc_signal<word<10>> m1{"m1"};
  Fig3_2 dut;
  SplitMix64 rng{seed};
  Hash h;
  std::uint64_t clocks = 0, pixels = 0, k = 0, limit;
  bool started = false;

  SC_HAS_PROCESS(Testbench);
  Testbench(sc_module_name n, const std::string& roms, std::uint64_t n_clocks)
      : sc_module(n), dut("fig3_2", roms), limit(n_clocks) {
    // clang-format off
    dut.clk(clk); dut.start(start); dut.dphi(dphi); dut.psi(psi); dut.phi(phi); dut.cos_beta(cos_beta); dut.m1(m1);
    SC_METHOD(frame_buffer);
    sensitive << clk.pos();
    dont_initialize();
    SC_METHOD(host); // also once at initialisation: the first span (one writer per signal)
    sensitive << clk.neg();
  }
  void load() {
    const Span32 s = next_span(rng);
    dphi.write(s.dphi); phi.write(s.phi); psi.write(s.psi); cos_beta.write(s.cos_beta); m1.write(s.m1);
    // clang-format on
    start.write(true);
    k = 0;
  }
  void frame_buffer() {
    if (dut.wg_y.read()) {
      h.mix(dut.ct_q.read().to_uint64());
      h.mix(dut.mul_p.read().to_uint64());
      ++pixels;
    }
  }
  void host() {
    if (!started) {
      started = true;
      load();
      return;
    }
    ++clocks;
    if (++k == 1) start.write(false);
    if (dut.seq.done.read() && !dut.seq.busy.read()) {
      h.mix(k);
      load();
    }
    if (clocks == limit) sc_stop();
  }
};

} // namespace

int sc_main(int argc, char** argv) {
  return sc::systemc_main<Testbench>(argc, argv, [](const Testbench& tb) { return tb.pixels; });
}
