// Verilator harness for fig3_6.v: the stimulus and hash of
// host/bench/workload.hpp; with PEER_TRACE every signal into a VCD.
#include "tests/peers/peer_common.hpp"

#include "Vfig3_6.h"
#include "verilated.h"
#ifdef PEER_TRACE
#include "verilated_vcd_c.h"
#endif

#include <memory>

using namespace hwsim::peers;

int main(int argc, char** argv) {
  const Args a = parse_args(argc, argv);
  const std::string prom = "+prom=" + a.roms + "/fig3_6_prom.hex", crom = "+crom=" + a.roms + "/fig3_6_crom.hex";
  const char* vargv[] = {argv[0], prom.c_str(), crom.c_str()};
  auto ctx = std::make_unique<VerilatedContext>();
  ctx->commandArgs(3, vargv);
  auto top = std::make_unique<Vfig3_6>(ctx.get());
#ifdef PEER_TRACE
  ctx->traceEverOn(true);
  auto vcd = std::make_unique<VerilatedVcdC>();
  top->trace(vcd.get(), 99);
  if (a.vcd.empty()) fail("this peer traces: give --vcd FILE");
  vcd->open(a.vcd.c_str());
#define DUMP() vcd->dump(t += 5000)
#else
  if (!a.vcd.empty()) fail("this peer was built without tracing (use peer_fig3_6_verilator_trace)");
#define DUMP() (void)0
#endif
  std::uint64_t t = 0;

  SplitMix64 rng(seed);
  Hash h;
  const auto load = [&] {
    const Pixel36 p = next_pixel(rng);
    top->cos_gamma = p.cos_gamma, top->n = p.n, top->ks_r = p.ks_r, top->ks_g = p.ks_g, top->ks_b = p.ks_b;
  };
  const Stopwatch t0;
  top->start = 1;
  load();
  top->clk = 0;
  top->eval();
  std::uint64_t clocks = 0;
  for (; clocks < a.clocks; ++clocks) {
    top->clk = 1;
    top->eval();
    DUMP();
    h.mix(top->w);
    h.mix(top->spec_r);
    h.mix(top->spec_g);
    h.mix(top->spec_b);
    load();
    top->clk = 0;
    top->eval();
    DUMP();
  }
#ifdef PEER_TRACE
  vcd->close();
#endif
  const double wall = t0.wall(), cpu = t0.cpu();
  top->final();
  report(clocks, clocks, h.h, wall, cpu);
  return 0;
}
