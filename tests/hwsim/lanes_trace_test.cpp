// Traced lanes (BenchLanes::run with `show`, compiled::Lanes::show): each
// lane's VCD must be the one a single instance writes for the same stimulus,
// byte for byte — same header, same timestamps, same value changes — for
// every catalogue schematic, with more stimuli than lanes, of different
// lengths, so lanes retire at different clocks and take new work mid-batch,
// and untraced lanes beside the traced ones.
// The expected text is an independent single-instance run (a fresh instance,
// a VcdWriter on it, Bench::run), never the lanes' own output.
#include "blocks/benches/bench_lanes.hpp"
#include "blocks/benches/catalogue.hpp"
#include "blocks/benches/ch4/fig4_10.hpp"
#include "hwsim/trace/vcd.hpp"
#include "tests/hwsim/lane_jobs.hpp"

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <set>
#include <string>
#include <vector>

using namespace hwsim;
using schematics::Values;

namespace {

using testing::show_words;

// A VCD written into memory: a fresh instance of the schematic with a
// VcdWriter on it, opened before anything is loaded (as `hwsim run --vcd`).
struct Dump {
  schematics::Instance inst;
  char* buf = nullptr;
  std::size_t len = 0;
  std::FILE* file = nullptr;
  std::unique_ptr<VcdWriter> vcd;
  Dump(const std::string& id, const schematics::Params& p) : inst(schematics::instantiate(id, p)) {
    file = open_memstream(&buf, &len);
    REQUIRE(file != nullptr);
    vcd = std::make_unique<VcdWriter>(*inst.sim, file, id + ".vcd");
  }
  ~Dump() {
    vcd.reset();
    if (file) std::fclose(file);
    std::free(buf);
  }
  std::string text() {
    vcd->close();
    std::fflush(file);
    return std::string(buf, len);
  }
};

struct Expected {
  std::vector<std::string> vcd, outputs;
  std::vector<std::uint64_t> clocks;
};

Expected single_instances(const std::string& id, const schematics::Params& p, const std::vector<Values>& inputs) {
  Expected e;
  for (const Values& in : inputs) {
    Dump d(id, p);
    e.clocks.push_back(d.inst.top->run(in));
    e.outputs.push_back(show_words(d.inst.top->outputs()));
    e.vcd.push_back(d.text());
  }
  return e;
}

// Every job traced, each into a fresh instance's VCD; the lanes' results.
struct Got {
  std::vector<std::string> vcd, outputs;
  std::vector<std::uint64_t> clocks;
  std::uint64_t cycles = 0;
};

Got traced_lanes(const std::string& id, const schematics::Params& p, const std::vector<Values>& inputs, int lanes,
                 schematics::BenchLanes::Reads reads) {
  Got g;
  g.vcd.resize(inputs.size());
  g.outputs.resize(inputs.size());
  g.clocks.resize(inputs.size(), 0);
  std::vector<std::unique_ptr<Dump>> dumps(inputs.size());
  schematics::Instance tmpl = schematics::instantiate(id, p);
  schematics::BenchLanes batch(*tmpl.top, lanes);
  batch.run(
      inputs.size(), testing::load_once(inputs),
      [&](std::size_t j, int, schematics::Bench& b, std::uint64_t c) {
        g.clocks[j] = c;
        g.outputs[j] = show_words(b.outputs());
        if (dumps[j]) g.vcd[j] = dumps[j]->text();
        dumps[j].reset();
      },
      schematics::Bench::kMaxClocks, reads,
      [&](std::size_t j, int) -> schematics::Bench* {
        if (j % 3 == 1) return nullptr; // untraced, beside traced lanes
        dumps[j] = std::make_unique<Dump>(id, p);
        return dumps[j]->inst.top.get();
      });
  g.cycles = batch.cycles();
  return g;
}

// Whether the runs took different numbers of clocks (so lanes retired at
// different clocks); a microprogram of fixed length cannot.
bool check_same(const std::string& id, const schematics::Params& p, std::size_t n, std::uint64_t seed, int lanes) {
  schematics::Instance probe = schematics::instantiate(id, p);
  const std::vector<Values> inputs = probe.top->sweep_inputs(n, seed, {});
  REQUIRE(inputs.size() >= 3);
  const Expected e = single_instances(id, p, inputs);
  // A sink's record is fig4_10's output (the render reads only the state);
  // the others' are words, which only a whole lane's state gives back.
  const Got g =
      traced_lanes(id, p, inputs, lanes,
                   id == "fig4_10" ? schematics::BenchLanes::Reads::state : schematics::BenchLanes::Reads::all);
  std::set<std::string> distinct;
  for (std::size_t j = 0; j < inputs.size(); ++j) {
    CAPTURE(j);
    CHECK(g.clocks[j] == e.clocks[j]);
    CHECK(g.outputs[j] == e.outputs[j]);
    if (j % 3 == 1) continue; // (untraced)
    CHECK(g.vcd[j] == e.vcd[j]);
    distinct.insert(e.vcd[j]);
    // Not vacuous: a header, the initial values, and changes after them.
    CHECK(e.vcd[j].find("$enddefinitions $end\n#0\n$dumpvars\n") != std::string::npos);
  }
  // Different stimuli write different VCDs: a lane shown another lane's
  // words, or one clock early or late, could not pass.
  CHECK(distinct.size() >= 3);
  const bool varied = std::set<std::uint64_t>(e.clocks.begin(), e.clocks.end()).size() >= 2;
  if (probe.top->sequencer() != nullptr) {
    for (const std::string& v : e.vcd)
      CHECK(v.find(fmt::format("\n#{}\n", probe.top->clock().period() / 2)) != std::string::npos);
    if (lanes > 1) {
      std::uint64_t sum = 0;
      for (std::uint64_t c : e.clocks) sum += c;
      CHECK(g.cycles < sum); // the lanes ran side by side
    }
  }
  return varied;
}

} // namespace

TEST_CASE("every catalogue schematic's traced lanes each write a single instance's VCD, byte for byte") {
  std::set<std::string> varied;
  for (const auto& e : schematics::catalogue()) {
    const std::string id = e.info.id;
    CAPTURE(id);
    // More stimuli than lanes: a lane that finishes takes the next mid-batch.
    if (check_same(id, {}, 7, 5, 3)) varied.insert(id);
  }
  // Runs of different lengths, lanes retiring at different clocks: the
  // span benches (the others' microprograms take a fixed number of clocks).
  CHECK(varied.count("fig4_10") == 1);
  CHECK(varied.size() >= 3);
}

TEST_CASE("traced lanes write fig4_10's single-instance VCDs under other methods and BRDFs") {
  for (const auto& [method, brdf] :
       {std::pair{"quadratic", "phong"}, std::pair{"angular", "schlick"}, std::pair{"fwd-diff", "cq7"}}) {
    CAPTURE(method);
    CAPTURE(brdf);
    schematics::Params p;
    p.values["method"] = method;
    p.values["brdf"] = brdf;
    CHECK(check_same("fig4_10", p, 6, 9, 4));
  }
}

TEST_CASE("one traced lane carries one VCD over jobs run one after another, as one instance writes it") {
  // Shown to the lanes' own template, each job continues from the state and
  // time the last one left: the VCD of a single instance that runs the
  // jobs back to back (fig4_10's two lights a span, ACC carried between).
  using SpanInput = schematics::Fig4_10Bench::SpanInput;
  const auto jobs = testing::two_light_jobs(4, 29);
  std::string expected;
  {
    Dump one("fig4_10", {});
    auto& hw = static_cast<schematics::Fig4_10Bench&>(*one.inst.top);
    for (const auto& job : jobs)
      for (const SpanInput& s : job) hw.run_span(s);
    expected = one.text();
  }
  Dump d("fig4_10", {}); // the template: its VCD is the lanes'
  auto& hw = static_cast<schematics::Fig4_10Bench&>(*d.inst.top);
  schematics::BenchLanes batch(hw, 1);
  batch.run(
      jobs.size(), testing::load_jobs(hw, jobs), [&](std::size_t, int, schematics::Bench&, std::uint64_t) {},
      schematics::Bench::kMaxClocks, schematics::BenchLanes::Reads::state, [&](std::size_t, int) { return &hw; });
  const std::string got = d.text();
  CHECK(got.size() > 10000);
  CHECK(got == expected);
}
