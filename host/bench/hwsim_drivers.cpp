// `hwsim bench`'s hwsim drivers: each builds its schematic, attaches a VCD
// of every signal when asked, waits at `go` (so parallel instances start
// together) and times its clock loop, the VCD's close (its last flush)
// included. The stimulus is the peers' (host/bench/workload.hpp).
#include "host/bench/bench_rows.hpp"

#include "blocks/benches/catalogue.hpp"
#include "blocks/benches/ch3/fig3_2.hpp"
#include "blocks/benches/ch3/fig3_6.hpp"
#include "blocks/benches/ch4/fig4_10.hpp"
#include "host/bench/workload.hpp"
#include "hwsim/trace/vcd.hpp"

#include <cmath>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace hwsim::host::bench {

namespace {

namespace fs = std::filesystem;

struct Traced {
  std::unique_ptr<VcdWriter> vcd;
  std::string path;
  Traced(Simulator& sim, const std::string& p) : path(p) {
    if (!p.empty()) vcd = std::make_unique<VcdWriter>(sim, p);
  }
  void close(Run& r) {
    if (!vcd) return;
    vcd->close();
    r.vcd_bytes = fs::file_size(path);
  }
};

schematics::Params with(Scheduling scheduling) {
  schematics::Params p;
  p.scheduling = scheduling;
  return p;
}

// What every driver does before its clock loop (the schematic built, its
// VCD opened, the wait at `go`) and after it (the VCD closed inside the
// timing, the hash).
struct Setup {
  schematics::Instance inst;
  Traced tr;
  Setup(const char* id, Scheduling scheduling, const std::string& vcd_path, StartLine* go)
      : inst(schematics::instantiate(id, with(scheduling))), tr(*inst.sim, vcd_path) {
    if (go) go->wait();
  }
  template <class B> B& bench() { return static_cast<B&>(*inst.top); }
  Run finish(Run r, const Timer& t, const peers::Hash& h) {
    tr.close(r);
    t.stop(r);
    r.hash = h.h;
    return r;
  }
};

Run hwsim_fig3_2(std::uint64_t clocks, const std::string& vcd_path, StartLine* go, Scheduling scheduling) {
  Setup set("fig3_2", scheduling, vcd_path, go);
  auto& b = set.bench<schematics::Fig3_2Bench>();
  auto& s = b.dev;
  peers::SplitMix64 rng(peers::seed);
  peers::Hash h;
  Run r;
  const Timer t;
  bool first = true;
  while (r.clocks < clocks) {
    load_span(s, peers::next_span(rng));
    b.start().write(1);
    // A later span is written after a rising edge and committed with the
    // falling one; the first must settle before the first edge.
    if (first) set.inst.sim->settle();
    first = false;
    std::uint64_t k = 0;
    bool done = false;
    while (r.clocks < clocks) {
      b.clock().step();
      ++k;
      ++r.clocks;
      if (k == 1) b.start().write(0);
      if ((done = b.finished())) break;
    }
    r.pixels += mix_writes(s, h);
    if (done) h.mix(k);
  }
  return set.finish(r, t, h);
}

Run hwsim_fig3_6(std::uint64_t clocks, const std::string& vcd_path, StartLine* go, Scheduling scheduling) {
  Setup set("fig3_6", scheduling, vcd_path, go);
  auto& b = set.bench<schematics::Fig3_6Bench>();
  auto& s = b.dev;
  peers::SplitMix64 rng(peers::seed);
  peers::Hash h;
  Run r;
  const Timer t;
  // (Inlined: called once a clock, a call costs more than its five writes.)
  const auto put = [&](const peers::Pixel36& p) __attribute__((always_inline)) {
    s.cos_gamma.write(p.cos_gamma);
    s.n.write(p.n);
    s.ks_r.write(p.ks_r);
    s.ks_g.write(p.ks_g);
    s.ks_b.write(p.ks_b);
  };
  b.start().write(1);
  put(peers::next_pixel(rng));
  set.inst.sim->settle();
  const Signal& w = s.w_word();
  Clock& clock = b.clock();
  for (std::uint64_t k = 0; k < clocks; ++k) {
    clock.step();
    h.mix(w.read());
    h.mix(s.mul3.p.read());
    h.mix(s.mul4.p.read());
    h.mix(s.mul5.p.read());
    // Pixel k+1's words, committed with the falling edge before edge k+1.
    put(peers::next_pixel(rng));
  }
  r.clocks = r.pixels = clocks;
  return set.finish(r, t, h);
}

// The whole Fig. 4.10 subsystem (its default method and model), span after
// span as the renderer drives it: one light, end normals up to 60° apart, H
// anywhere, m = 2 … 256 (fig4_10_span). Its peer is Verilator on its export
// (export_peer.cpp).
Run hwsim_fig4_10(std::uint64_t clocks, const std::string& vcd_path, StartLine* go, Scheduling scheduling) {
  Setup set("fig4_10", scheduling, vcd_path, go);
  auto& s = set.bench<schematics::Fig4_10Bench>();
  schematics::Rng rng(peers::seed);
  peers::Hash h;
  Run r;
  std::vector<std::uint8_t> px(3 * schematics::Fig4_10Bench::max_m);
  const Timer t;
  while (r.clocks < clocks) {
    const schematics::Fig4_10Bench::SpanInput in = fig4_10_span(rng);
    const std::uint64_t k = s.run_span(in);
    if (!s.read_pixels(px.data())) throw std::runtime_error("fig4_10: a pixel was not written exactly once");
    for (int i = 0; i < 3 * in.m; ++i) h.mix(px[static_cast<std::size_t>(i)]);
    h.mix(k);
    r.clocks += k;
    r.pixels += static_cast<std::uint64_t>(in.m);
  }
  return set.finish(r, t, h);
}

} // namespace

void load_span(figures::Fig3_2& s, const peers::Span32& sp) {
  s.dphi.write(sp.dphi);
  s.phi.write(sp.phi);
  s.psi.write(sp.psi);
  s.cos_beta.write(sp.cos_beta);
  s.m1.write(sp.m1);
  s.fbx.clear(sp.m1 + 1);
  s.fbd.clear(sp.m1 + 1);
}

std::uint64_t mix_writes(const figures::Fig3_2& s, peers::Hash& h) {
  const auto& x = s.fbx.words();
  const auto& d = s.fbd.words();
  for (std::size_t i = 0; i < x.size(); ++i) {
    h.mix(x[i]);
    h.mix(d[i]);
  }
  return x.size();
}

schematics::Fig4_10Bench::SpanInput fig4_10_span(schematics::Rng& rng) {
  const auto unit = [&] {
    for (;;) {
      const schematics::subsystem::Vec3 v{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0.2, 1)};
      const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      if (n > 0.3 && n <= 1) return schematics::subsystem::Vec3{v[0] / n, v[1] / n, v[2] / n};
    }
  };
  schematics::Fig4_10Bench::SpanInput in;
  in.m = 2 + static_cast<int>(rng.next() % 255);
  in.na = unit();
  do in.nb = unit();
  while (in.na[0] * in.nb[0] + in.na[1] * in.nb[1] + in.na[2] * in.nb[2] < 0.5); // ≤ 60° apart
  in.la = in.lb = unit();
  in.v = {0, 0, 1};
  in.ambient = {0.1, 0.1, 0.1};
  in.kd = {rng.uniform(0, 0.6), rng.uniform(0, 0.6), rng.uniform(0, 0.6)};
  in.ks = {rng.uniform(0, 0.3), rng.uniform(0, 0.3), rng.uniform(0, 0.3)};
  in.n = static_cast<double>(1 + rng.next() % 200);
  return in;
}

const Case bench_cases[] = {
    {"fig3_2", "cos γ along spans of 2–257 pixels back to back (microcoded: m + 2 … m + 5 clocks a span)", 4'000'000,
     1'000'000, &hwsim_fig3_2, true, &lanes_fig3_2},
    {"fig3_6", "specular W and R, G, B, one pixel a clock (RG1–RG5 load every clock)", 4'000'000, 1'000'000,
     &hwsim_fig3_6, true, &lanes_fig3_6},
    {"fig4_10",
     "the whole subsystem, span after span (m = 2 … 256, one light; whole spans, so a run may pass N clocks)", 400'000,
     100'000, &hwsim_fig4_10, false, &lanes_fig4_10, true},
};

std::span<const Case> cases() { return bench_cases; }

} // namespace hwsim::host::bench
