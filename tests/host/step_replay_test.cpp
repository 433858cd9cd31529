// Going back in a step session gives, bit for bit, the words of a fresh run
// to the same clock: on every microcoded schematic of the catalogue, at
// clocks before, on and after a second load, back and then forward again.
#include "host/cli/cli_support.hpp"
#include "host/cli/step/time_machine.hpp"

#include <doctest/doctest.h>

#include <cstdint>
#include <string>
#include <vector>

using namespace hwsim;
using namespace hwsim::host;

namespace {

struct State {
  std::uint64_t clock, time;
  std::vector<std::uint64_t> words;
  bool operator==(const State&) const = default;
};

State state_of(schematics::Bench& s) {
  State st{s.clock().cycles(), s.sim().now(), {}};
  for (const Signal* sig : s.sim().signals()) st.words.push_back(sig->read());
  return st;
}

// A fresh instance driven by hand, as a session without going back would:
// the example loaded at clock 0 and again at clock `reload`, `c` clocks.
State fresh(const std::string& id, const schematics::Values& in, std::uint64_t reload, std::uint64_t c) {
  auto inst = build(id, {});
  schematics::Bench& s = *inst.top;
  s.begin(in);
  while (s.clock().cycles() < c) {
    s.step_clock();
    if (s.clock().cycles() == reload) s.begin(in);
  }
  return state_of(s);
}

} // namespace

TEST_CASE("back and forward in time equal a fresh run to the same clock on every microcoded schematic") {
  std::vector<std::string> microcoded;
  for (const auto& e : schematics::catalogue()) {
    const std::string id = e.info.id;
    auto probe = build(id, {});
    if (probe.top->sequencer() == nullptr) continue;
    microcoded.push_back(id);
    CAPTURE(id);
    schematics::Values in;
    default_inputs(*probe.top, in);
    const std::uint64_t n = probe.top->run(in); // clocks of one computation

    step::TimeMachine tm([id] { return build(id, {}); }, in);
    while (!tm.top().finished() || tm.clock() == 0) tm.step();
    REQUIRE(tm.clock() == n);
    tm.loaded(in);
    tm.top().begin(in); // as the session's load does after recording it
    const std::uint64_t end = n + n / 2 + 1;
    while (tm.clock() < end) tm.step();
    const State at_end = state_of(tm.top());
    CHECK(at_end == fresh(id, in, n, end));

    // Back to clocks before, at and after the second load, then forward
    // across it again (the recorded load made again at clock n).
    for (const std::uint64_t c : {std::uint64_t{0}, std::uint64_t{1}, n / 2, n - 1, n, n + 1, end - 1}) {
      CAPTURE(c);
      tm.go_to(c);
      CHECK(state_of(tm.top()) == fresh(id, in, n, c));
    }
    tm.go_to(1);
    tm.go_to(end);
    CHECK(state_of(tm.top()) == at_end);
  }
  // Every schematic but the combinational ones (fig2_4, h, fig2_8).
  CHECK(microcoded == std::vector<std::string>{"fig2_5", "fig2_6", "fig2_7", "baseline_norm", "fig2_9a", "fig2_9b",
                                               "fig2_10", "fig3_2", "fig3_3", "fig3_5", "fig3_6", "fig3_7", "cosn",
                                               "lyon4", "lyon8", "schlick", "baseline_specular", "fig4_10"});
}
