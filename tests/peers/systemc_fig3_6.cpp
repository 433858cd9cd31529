// Fig. 3.6 in SystemC 2.3: one module per component of
// blocks/figures/ch3/fig3_6.cpp (clamp=prom), sc_signals between them, an
// sc_clock (10 ns, first rising edge at 5 ns). start is held high; on each
// falling edge the testbench hashes W and R, G, B and writes the next pixel.
#include "tests/peers/systemc_primitives.hpp"

using namespace hwsim::peers;
using namespace hwsim::peers::sc;

namespace {

// CMP: cos γ > boundary word (signed).
bool greater_signed(std::uint64_t a, std::uint64_t b) { return sext(a, 18) > sext(b, 18); }

struct KeyBlock : sc_module { // BK: d when open, else 0
  sc_in<word<17>> d;
  sc_in<bool> open;
  sc_out<word<17>> y;
  SC_HAS_PROCESS(KeyBlock);
  explicit KeyBlock(sc_module_name n) : sc_module(n) {
    SC_METHOD(eval);
    sensitive << d << open;
  }
  void eval() { y.write(open.read() ? d.read() : word<17>(0)); }
};

using ColourMul = Multiplier<17, false, 17, false, 16, true, 17, false>;

struct Fig3_6 : sc_module {
  sc_in<bool> clk, start;
  sc_in<word<18>> cos_gamma;
  sc_in<word<8>> n;
  sc_in<word<17>> ks_r, ks_g, ks_b;

  sc_signal<bool> zero{"zero", false}, one{"one", true}, rg_en{"RG_en"};
  sc_signal<word<18>> k1{"K1", 0x10000};
  sc_signal<word<18>> rg1_q{"RG1_q"}, sm1_sum{"Sm1_sum"}, mul1_p{"MUL1_p"}, sm2_sum{"Sm2_sum"}, prom_data{"PROM_data"};
  sc_signal<word<8>> rg2_q{"RG2_q"};
  sc_signal<word<17>> rg3_q{"RG3_q"}, rg4_q{"RG4_q"}, rg5_q{"RG5_q"}, mul2_p{"MUL2_p"}, w{"BK_y"}, spec_r{"MUL3_p"},
      spec_g{"MUL4_p"}, spec_b{"MUL5_p"};
  sc_signal<bool> sm1_sign{"Sm1_sign"}, sm2_sign{"Sm2_sign"}, cmp_gt{"CMP_gt"};

  Register<18> rg1{"RG1"};
  Register<8> rg2{"RG2"};
  Register<17> rg3{"RG3"}, rg4{"RG4"}, rg5{"RG5"};
  Adder<18, true> sm1{"Sm1"}, sm2{"Sm2"};
  Multiplier<18, true, 8, false, 1, false, 18, true> mul1{"MUL1"}; // × n/2 (N2: RG2's bits, u7.1), truncated
  Multiplier<18, true, 18, true, 16, true, 17, false> mul2{"MUL2"};
  Prom<8, 18> prom;
  Comparator<18, greater_signed> cmp{"CMP"};
  KeyBlock bk{"BK"};
  ColourMul mul3{"MUL3"}, mul4{"MUL4"}, mul5{"MUL5"};
  Sequencer<1, 1, 1, 1, 0> seq;

  Fig3_6(sc_module_name nm, const std::string& roms)
      : sc_module(nm), prom("PROM", load_image(roms + "/fig3_6_prom.hex", 256)),
        seq("SEQ", load_image(roms + "/fig3_6_crom.hex", 2)) {
    // clang-format off
    seq.clk(clk); seq.start(start); seq.status[0](zero); seq.ctl[0](rg_en);
    Register<17>* rg[] = {&rg3, &rg4, &rg5};
    sc_in<word<17>>* ks[] = {&ks_r, &ks_g, &ks_b};
    sc_signal<word<17>>* q[] = {&rg3_q, &rg4_q, &rg5_q};
    for (int i = 0; i < 3; ++i) {
      rg[i]->clk(clk); rg[i]->en(rg_en); rg[i]->clr(zero); rg[i]->d(*ks[i]); rg[i]->q(*q[i]);
    }
    rg1.clk(clk); rg1.en(rg_en); rg1.clr(zero); rg1.d(cos_gamma); rg1.q(rg1_q);
    rg2.clk(clk); rg2.en(rg_en); rg2.clr(zero); rg2.d(n); rg2.q(rg2_q);
    sm1.a(rg1_q); sm1.b(k1); sm1.sub(one); sm1.cin(one); sm1.sum(sm1_sum); sm1.sign(sm1_sign);
    mul1.a(sm1_sum); mul1.b(rg2_q); mul1.p(mul1_p);
    sm2.a(mul1_p); sm2.b(k1); sm2.sub(zero); sm2.cin(zero); sm2.sum(sm2_sum); sm2.sign(sm2_sign);
    mul2.a(sm2_sum); mul2.b(sm2_sum); mul2.p(mul2_p);
    prom.addr(rg2_q); prom.data(prom_data);
    cmp.a(rg1_q); cmp.b(prom_data); cmp.y(cmp_gt);
    bk.d(mul2_p); bk.open(cmp_gt); bk.y(w);
    mul3.a(w); mul3.b(rg3_q); mul3.p(spec_r);
    mul4.a(w); mul4.b(rg4_q); mul4.p(spec_g);
    mul5.a(w); mul5.b(rg5_q); mul5.p(spec_b);
    // clang-format on
  }
};

struct Testbench : sc_module {
  sc_in<bool> clk;
  sc_signal<bool> start{"start", true};
  sc_signal<word<18>> cos_gamma{"cos_gamma"};
  sc_signal<word<8>> n{"n"};
  sc_signal<word<17>> ks_r{"ks_r"}, ks_g{"ks_g"}, ks_b{"ks_b"};
  Fig3_6 dut;
  SplitMix64 rng{seed};
  Hash h;
  std::uint64_t clocks = 0, limit;
  bool started = false;

  SC_HAS_PROCESS(Testbench);
  Testbench(sc_module_name nm, const std::string& roms, std::uint64_t n_clocks)
      : sc_module(nm), dut("fig3_6", roms), limit(n_clocks) {
    // clang-format off
    dut.clk(clk); dut.start(start); dut.cos_gamma(cos_gamma); dut.n(n);
    dut.ks_r(ks_r); dut.ks_g(ks_g); dut.ks_b(ks_b);
    SC_METHOD(host); // also once at initialisation: pixel 0 (one writer per signal)
    sensitive << clk.neg();
  }
  void load() {
    const Pixel36 p = next_pixel(rng);
    cos_gamma.write(p.cos_gamma); n.write(p.n); ks_r.write(p.ks_r); ks_g.write(p.ks_g); ks_b.write(p.ks_b);
    // clang-format on
  }
  void host() {
    if (!started) {
      started = true;
      load();
      return;
    }
    h.mix(dut.w.read().to_uint64());
    h.mix(dut.spec_r.read().to_uint64());
    h.mix(dut.spec_g.read().to_uint64());
    h.mix(dut.spec_b.read().to_uint64());
    load();
    if (++clocks == limit) sc_stop();
  }
};

} // namespace

int sc_main(int argc, char** argv) {
  return sc::systemc_main<Testbench>(argc, argv, [](const Testbench& tb) { return tb.clocks; });
}
