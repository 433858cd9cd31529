// What every Verilator harness sets up the same way: the context, given the
// ROM images as plusargs (+prom, +crom), the model, and with PEER_TRACE
// every signal of the model into the VCD --vcd names (VerilatedVcdC),
// dumped after each eval as hwsim samples after each time step.
#pragma once

#include "tests/peers/peer_common.hpp"

#include "verilated.h"
#ifdef PEER_TRACE
#include "verilated_vcd_c.h"
#endif

#include <memory>
#include <string>

namespace hwsim::peers {

template <class Model> class VerilatorPeer {
public:
  /// `id`: the schematic, whose ROM images are ID_prom.hex and ID_crom.hex in --roms.
  VerilatorPeer(const Args& a, const char* argv0, const std::string& id)
      : prom_("+prom=" + a.roms + "/" + id + "_prom.hex"), crom_("+crom=" + a.roms + "/" + id + "_crom.hex") {
    const char* vargv[] = {argv0, prom_.c_str(), crom_.c_str()};
    ctx_->commandArgs(3, vargv);
    top = std::make_unique<Model>(ctx_.get());
#ifdef PEER_TRACE
    ctx_->traceEverOn(true);
    top->trace(vcd_.get(), 99);
    if (a.vcd.empty()) fail("this peer traces: give --vcd FILE");
    vcd_->open(a.vcd.c_str());
#else
    if (!a.vcd.empty()) fail("this peer was built without tracing (use peer_" + id + "_verilator_trace)");
#endif
  }

  /// The clock to `level` and the model evaluated; with PEER_TRACE its
  /// signals then into the VCD, half a clock on.
  void clock(int level) {
    top->clk = level;
    top->eval();
#ifdef PEER_TRACE
    vcd_->dump(t_ += 5000);
#endif
  }

  /// The run's end: the VCD closed (inside the timing, as hwsim's), the
  /// times taken, the model finalised, the outcome reported.
  int finish(const Stopwatch& t0, std::uint64_t clocks, std::uint64_t pixels, std::uint64_t hash) {
#ifdef PEER_TRACE
    vcd_->close();
#endif
    const double wall = t0.wall(), cpu = t0.cpu();
    top->final();
    report(clocks, pixels, hash, wall, cpu);
    return 0;
  }

private:
  std::string prom_, crom_;
  std::unique_ptr<VerilatedContext> ctx_ = std::make_unique<VerilatedContext>();

public:
  std::unique_ptr<Model> top;

private:
#ifdef PEER_TRACE
  std::unique_ptr<VerilatedVcdC> vcd_ = std::make_unique<VerilatedVcdC>();
  std::uint64_t t_ = 0;
#endif
};

} // namespace hwsim::peers
