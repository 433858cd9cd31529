// Verilator harness for fig3_2.v: the stimulus and hash of
// host/bench/workload.hpp, the way a Verilator user drives a model — set
// the inputs, toggle clk, eval(). With PEER_TRACE, every signal of the model
// goes into a VCD (verilator_peer.hpp).
#include "tests/peers/verilator_peer.hpp"

#include "Vfig3_2.h"

using namespace hwsim::peers;

int main(int argc, char** argv) {
  const Args a = parse_args(argc, argv);
  VerilatorPeer<Vfig3_2> peer(a, argv[0], "fig3_2");
  const auto& top = peer.top;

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
    peer.clock(1);
    ++clocks;
    if (++k == 1) top->start = 0;
    if (top->done && !top->busy) {
      h.mix(k);
      load();
    }
    peer.clock(0);
  }
  return peer.finish(t0, clocks, pixels, h.h);
}
