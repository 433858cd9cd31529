// Lanes (compiled::Lanes, schematics::BenchLanes): L instances of one
// netlist in lock-step must each give what one instance gives — for every
// catalogue schematic, every lane's outputs equal a single instance's bit
// for bit, on inputs different in every lane, with more runs than lanes (so
// lanes that finish take the next run while the others are mid-run) and
// runs of different lengths.
#include "blocks/benches/bench_lanes.hpp"
#include "blocks/benches/catalogue.hpp"
#include "blocks/benches/ch4/fig4_10.hpp"
#include "hwsim/core/simulator.hpp"
#include "tests/hwsim/lane_jobs.hpp"

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

using namespace hwsim;
using schematics::Values;

namespace {

using testing::show_words;

} // namespace

TEST_CASE("every catalogue schematic's lanes each give a single instance's outputs, bit for bit") {
  for (const auto& e : schematics::catalogue()) {
    const std::string id = e.info.id;
    CAPTURE(id);
    for (int lanes : {1, 3, 8}) {
      CAPTURE(lanes);
      // Runs of different inputs (a sweep's: different in every lane, and
      // for the span benches of different lengths), more than the lanes.
      schematics::Instance one = schematics::instantiate(id);
      const std::size_t n = static_cast<std::size_t>(2 * lanes + 3);
      const std::vector<Values> inputs = one.top->sweep_inputs(n, 11 + static_cast<std::uint64_t>(lanes), {});
      REQUIRE(inputs.size() >= static_cast<std::size_t>(lanes) + 1);
      std::vector<std::string> expected;
      std::vector<std::uint64_t> expected_clocks;
      for (const Values& in : inputs) {
        expected_clocks.push_back(one.top->run(in));
        expected.push_back(show_words(one.top->outputs()));
      }
      schematics::Instance tmpl = schematics::instantiate(id);
      schematics::BenchLanes batch(*tmpl.top, lanes);
      std::vector<std::string> got(inputs.size());
      std::vector<std::uint64_t> clocks(inputs.size(), 0);
      std::vector<int> runs(inputs.size(), 0);
      batch.run(inputs.size(), testing::load_once(inputs),
                [&](std::size_t j, int, schematics::Bench& b, std::uint64_t c) {
                  ++runs[j];
                  clocks[j] = c;
                  got[j] = show_words(b.outputs());
                });
      for (std::size_t j = 0; j < inputs.size(); ++j) {
        CAPTURE(j);
        CHECK(runs[j] == 1);
        CHECK(clocks[j] == expected_clocks[j]);
        CHECK(got[j] == expected[j]);
      }
      // A sequenced device with more runs than lanes keeps every lane busy.
      if (tmpl.top->sequencer() != nullptr && lanes > 1)
        CHECK(batch.cycles() < [&] {
          std::uint64_t sum = 0;
          for (std::uint64_t c : expected_clocks) sum += c;
          return sum;
        }());
    }
  }
}

TEST_CASE("a lane's later run starts from the state its earlier run left, as on one instance (fig4_10's lights)") {
  // Two lights on one span: the second run's ACC starts from the first's
  // pixels, so the lane must carry the state from one run to the next.
  using SpanInput = schematics::Fig4_10Bench::SpanInput;
  const auto jobs = testing::two_light_jobs(7, 37);
  constexpr int px = 3 * schematics::Fig4_10Bench::max_m;
  std::vector<std::vector<std::uint8_t>> expected;
  {
    schematics::Instance one = schematics::instantiate("fig4_10");
    auto& hw = static_cast<schematics::Fig4_10Bench&>(*one.top);
    for (const auto& job : jobs) {
      for (const SpanInput& s : job) hw.run_span(s);
      std::vector<std::uint8_t> p(px, 0);
      REQUIRE(hw.read_pixels(p.data()));
      expected.push_back(p);
    }
  }
  schematics::Instance tmpl = schematics::instantiate("fig4_10");
  auto& hw = static_cast<schematics::Fig4_10Bench&>(*tmpl.top);
  schematics::BenchLanes batch(hw, 4);
  std::vector<std::vector<std::uint8_t>> got(jobs.size(), std::vector<std::uint8_t>(px, 0));
  batch.run(jobs.size(), testing::load_jobs(hw, jobs), [&](std::size_t j, int step, schematics::Bench&, std::uint64_t) {
    if (step == 1) CHECK(hw.read_pixels(got[j].data(), jobs[j][1].m));
  });
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    CAPTURE(j);
    CHECK(got[j] == expected[j]);
  }
}

TEST_CASE("lanes of a netlist the compiled schedule cannot take say why") {
  Simulator sim(1000, Scheduling::delta);
  struct Top : Module {
    using Module::Module;
  } top(sim, "top");
  sim.elaborate();
  CHECK_THROWS_AS(compiled::Lanes(sim, 4), std::invalid_argument);
  Simulator lev;
  Top t2(lev, "top");
  lev.elaborate();
  try {
    compiled::Lanes l(lev, 4);
    FAIL("no clock runs, yet lanes were built");
  } catch (const std::invalid_argument& e) {
    CHECK(std::string(e.what()) == "lanes: no clock runs");
  }
}
