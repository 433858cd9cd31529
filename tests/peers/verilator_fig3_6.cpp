// Verilator harness for fig3_6.v: the stimulus and hash of
// host/bench/workload.hpp; with PEER_TRACE every signal into a VCD.
#include "tests/peers/verilator_peer.hpp"

#include "Vfig3_6.h"

using namespace hwsim::peers;

int main(int argc, char** argv) {
  const Args a = parse_args(argc, argv);
  VerilatorPeer<Vfig3_6> peer(a, argv[0], "fig3_6");
  const auto& top = peer.top;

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
    peer.clock(1);
    h.mix(top->w);
    h.mix(top->spec_r);
    h.mix(top->spec_g);
    h.mix(top->spec_b);
    load();
    peer.clock(0);
  }
  return peer.finish(t0, clocks, clocks, h.h);
}
