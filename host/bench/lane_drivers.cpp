// The lane rows' drivers: the one-instance drivers' loops (hwsim_drivers.cpp),
// lane by lane.
#include "host/bench/lane_drivers.hpp"

#include "blocks/benches/bench_lanes.hpp"
#include "blocks/benches/catalogue.hpp"
#include "blocks/benches/ch3/fig3_2.hpp"
#include "blocks/benches/ch3/fig3_6.hpp"
#include "blocks/benches/ch4/fig4_10.hpp"
#include "host/bench/bench_rows.hpp"
#include "host/bench/workload.hpp"

#include <stdexcept>
#include <vector>

namespace hwsim::host {

namespace {

using bench::Timer;

schematics::Instance levelised(const char* id) {
  schematics::Params p;
  p.scheduling = Scheduling::levelised; // the lanes' template: loads and reads, nothing compiled for one
  return schematics::instantiate(id, p);
}

} // namespace

LaneRun lanes_fig3_2(std::uint64_t clocks, int L) {
  auto inst = levelised("fig3_2");
  auto& b = static_cast<schematics::Fig3_2Bench&>(*inst.top);
  auto& s = b.dev;
  schematics::BenchLanes lanes(b, L);
  std::vector<peers::SplitMix64> rng;
  std::vector<peers::Hash> h(static_cast<std::size_t>(L));
  for (int l = 0; l < L; ++l) rng.emplace_back(peers::seed + static_cast<std::uint64_t>(l));
  LaneRun r;
  const auto mix_writes = [&](peers::Hash& hl) { r.pixels += bench::mix_writes(s, hl); };
  const Timer t;
  // Every lane a span as soon as its last is done, as the one-instance loop.
  lanes.drive(
      [&](int l) {
        bench::load_span(s, peers::next_span(rng[static_cast<std::size_t>(l)]));
        return true;
      },
      [&](int l, std::uint64_t k) {
        mix_writes(h[static_cast<std::size_t>(l)]);
        h[static_cast<std::size_t>(l)].mix(k);
        return true;
      },
      clocks, schematics::Bench::kMaxClocks, schematics::BenchLanes::Reads::state);
  // Lane 0's span in flight at the last clock: its writes so far.
  lanes.lanes().get(0);
  mix_writes(h[0]);
  t.stop(r);
  r.clocks = clocks;
  r.all_clocks = clocks * static_cast<std::uint64_t>(L); // no lane idles
  r.hash = h[0].h;
  return r;
}

LaneRun lanes_fig3_6(std::uint64_t clocks, int L) {
  auto inst = levelised("fig3_6");
  auto& b = static_cast<schematics::Fig3_6Bench&>(*inst.top);
  auto& s = b.dev;
  b.start().write(1); // held high: RG1–RG5 load every clock
  inst.sim->settle();
  compiled::Lanes lanes(*inst.sim, L);
  const std::size_t n = static_cast<std::size_t>(L);
  // Every lane's stream, hash and words side by side: the host's loop over
  // the lanes is one the compiler vectorises, as the lanes' own are.
  std::vector<std::uint64_t> rng(n), h(n, peers::Hash{}.h);
  for (std::size_t l = 0; l < n; ++l) rng[l] = peers::seed + l;
  std::uint64_t* const cg = lanes.words(s.cos_gamma);
  std::uint64_t* const nn = lanes.words(s.n);
  std::uint64_t* const kr = lanes.words(s.ks_r);
  std::uint64_t* const kg = lanes.words(s.ks_g);
  std::uint64_t* const kb = lanes.words(s.ks_b);
  const std::uint64_t* const ww = lanes.words(s.w_word());
  const std::uint64_t* const pr = lanes.words(s.mul3.p);
  const std::uint64_t* const pg = lanes.words(s.mul4.p);
  const std::uint64_t* const pb = lanes.words(s.mul5.p);
  const auto put = [&] {
    for (std::size_t l = 0; l < n; ++l) {
      peers::SplitMix64 g(rng[l]);
      const peers::Pixel36 p = peers::next_pixel(g);
      rng[l] = g.state;
      cg[l] = p.cos_gamma;
      nn[l] = p.n;
      kr[l] = p.ks_r;
      kg[l] = p.ks_g;
      kb[l] = p.ks_b;
    }
    lanes.written();
  };
  const auto mix = [](std::uint64_t hv, std::uint64_t w) { return (hv ^ w) * 0x100000001b3ull; };
  LaneRun r;
  const Timer t;
  put();
  lanes.settle();
  for (std::uint64_t k = 0; k < clocks; ++k) {
    lanes.cycle();
    for (std::size_t l = 0; l < n; ++l) h[l] = mix(mix(mix(mix(h[l], ww[l]), pr[l]), pg[l]), pb[l]);
    put(); // pixel k+1's words, for the next cycle's falling edge
  }
  t.stop(r);
  r.clocks = clocks;
  r.all_clocks = r.pixels = clocks * static_cast<std::uint64_t>(L);
  r.hash = h[0];
  return r;
}

LaneRun lanes_fig4_10(std::uint64_t clocks, int L) {
  auto inst = levelised("fig4_10");
  auto& s = static_cast<schematics::Fig4_10Bench&>(*inst.top);
  schematics::BenchLanes lanes(s, L);
  std::vector<schematics::Rng> rng;
  for (int l = 0; l < L; ++l) rng.emplace_back(peers::seed + static_cast<std::uint64_t>(l));
  std::vector<peers::Hash> h(static_cast<std::size_t>(L));
  std::vector<int> m(static_cast<std::size_t>(L), 0);
  std::vector<std::uint8_t> px(3 * schematics::Fig4_10Bench::max_m);
  LaneRun r;
  const Timer t;
  // The spans of the one-instance driver (fig4_10_span), from each lane's stream.
  lanes.drive(
      [&](int l) {
        const schematics::Fig4_10Bench::SpanInput in = bench::fig4_10_span(rng[static_cast<std::size_t>(l)]);
        s.load_span(in);
        m[static_cast<std::size_t>(l)] = in.m;
        return true;
      },
      [&](int l, std::uint64_t k) {
        const int ml = m[static_cast<std::size_t>(l)];
        if (!s.read_pixels(px.data(), ml)) throw std::runtime_error("fig4_10: a pixel was not written exactly once");
        peers::Hash& hl = h[static_cast<std::size_t>(l)];
        for (int i = 0; i < 3 * ml; ++i) hl.mix(px[static_cast<std::size_t>(i)]);
        hl.mix(k);
        r.all_clocks += k;
        r.pixels += static_cast<std::uint64_t>(ml);
        if (l == 0) r.clocks += k;
        return r.clocks < clocks; // lane 0 ends where one instance ends; the others' spans in flight do not count
      },
      ~std::uint64_t{0}, schematics::Bench::kMaxClocks, schematics::BenchLanes::Reads::state);
  t.stop(r);
  r.hash = h[0].h;
  return r;
}

} // namespace hwsim::host
