// Verilator harness for fig3_2.v: the stimulus and hash of
// host/bench/workload.hpp, the way a Verilator user drives a model — set
// the inputs, toggle clk, eval(). With PEER_TRACE, every signal of the model
// goes into a VCD (VerilatedVcdC), dumped after each eval as hwsim samples
// after each time step.
#include "tests/peers/peer_common.hpp"

#include "Vfig3_2.h"
#include "verilated.h"
#ifdef PEER_TRACE
#include "verilated_vcd_c.h"
#endif

#include <memory>

using namespace hwsim::peers;

int main(int argc, char** argv) {
  const Args a = parse_args(argc, argv);
  const std::string prom = "+prom=" + a.roms + "/fig3_2_prom.hex", crom = "+crom=" + a.roms + "/fig3_2_crom.hex";
  const char* vargv[] = {argv[0], prom.c_str(), crom.c_str()};
  auto ctx = std::make_unique<VerilatedContext>();
  ctx->commandArgs(3, vargv);
  auto top = std::make_unique<Vfig3_2>(ctx.get());
#ifdef PEER_TRACE
  ctx->traceEverOn(true);
  auto vcd = std::make_unique<VerilatedVcdC>();
  top->trace(vcd.get(), 99);
  if (a.vcd.empty()) fail("this peer traces: give --vcd FILE");
  vcd->open(a.vcd.c_str());
#define DUMP() vcd->dump(t += 5000)
#else
  if (!a.vcd.empty()) fail("this peer was built without tracing (use peer_fig3_2_verilator_trace)");
#define DUMP() (void)0
#endif
  std::uint64_t t = 0;

  SplitMix64 rng(seed);
  Hash h;
  std::uint64_t clocks = 0, pixels = 0, k = 0;
  const auto load = [&] {
    const Span32 s = next_span(rng);
    top->dphi = s.dphi, top->phi = s.phi, top->psi = s.psi, top->cos_beta = s.cos_beta, top->m1 = s.m1;
    top->start = 1;
    k = 0;
  };
  const Stopwatch t0;
  load();
  top->clk = 0;
  top->eval();
  while (clocks < a.clocks) {
    if (top->fb_we) { // the frame buffer samples before the edge
      h.mix(top->fb_addr);
      h.mix(top->fb_data);
      ++pixels;
    }
    top->clk = 1;
    top->eval();
    DUMP();
    ++clocks;
    if (++k == 1) top->start = 0;
    if (top->done && !top->busy) {
      h.mix(k);
      load();
    }
    top->clk = 0;
    top->eval();
    DUMP();
  }
#ifdef PEER_TRACE
  vcd->close();
#endif
  const double wall = t0.wall(), cpu = t0.cpu();
  top->final();
  report(clocks, pixels, h.h, wall, cpu);
  return 0;
}
