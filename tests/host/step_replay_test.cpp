// Going back in a step session gives, bit for bit, the words and the cells'
// state of a fresh run to the same clock: on every microcoded schematic of
// the catalogue, at clocks before, on and after a second load and on either
// side of every snapshot kept, back and then forward again, and after a new
// load forks the history. The fresh runs build the schematic again and
// clock it from 0; the time machine restores snapshots.
#include "host/cli/cli_support.hpp"
#include "host/cli/step/time_machine.hpp"

#include <doctest/doctest.h>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cstdint>
#include <exception>
#include <string>
#include <utility>
#include <vector>

using namespace hwsim;
using namespace hwsim::host;

namespace {

using Loads = std::vector<std::pair<std::uint64_t, schematics::Values>>; // the loads after clock 0's

struct State {
  std::uint64_t clock, time;
  std::vector<std::uint64_t> words, cells; // every signal's word; every cell's state, end to end
  // Once a computation is done, the outputs the bench reads (its own state
  // among them: the span's length) or why it refuses them; as text, so a
  // pixel not written yet (NaN) equals itself.
  std::string out;
  std::string refused;
  bool operator==(const State&) const = default;
};

State state_of(schematics::Bench& s) {
  State st{s.clock().cycles(), s.sim().now(), {}, {}, {}, {}};
  for (const Signal* sig : s.sim().signals()) st.words.push_back(sig->read());
  for (const Cell* c : s.sim().cells())
    for (const CellState& cs : c->state) {
      st.cells.push_back(cs.words->size());
      st.cells.insert(st.cells.end(), cs.words->begin(), cs.words->end());
    }
  if (s.finished()) try {
      for (const auto& [name, v] : s.outputs()) st.out += fmt::format("{}={} ", name, fmt::join(v, ","));
    } catch (const std::exception& e) {
      st.refused = e.what();
    }
  return st;
}

// What differs between two states ("" if nothing), for the failure's message.
std::string differs(const State& a, const State& b) {
  if (a.clock != b.clock || a.time != b.time)
    return "clock " + std::to_string(a.clock) + " / " + std::to_string(b.clock);
  for (std::size_t i = 0; i < a.words.size() && i < b.words.size(); ++i)
    if (a.words[i] != b.words[i]) return "word " + std::to_string(i);
  if (a.cells != b.cells) return "cells' state";
  if (a.out != b.out) return "outputs";
  if (a.refused != b.refused) return "refused: '" + a.refused + "' / '" + b.refused + "'";
  return a == b ? "" : "sizes";
}

// A fresh instance driven by hand, as a session without going back would:
// `in` loaded at clock 0 and each of `reloads` at its clock, `c` clocks.
State fresh(const std::string& id, const schematics::Values& in, const Loads& reloads, std::uint64_t c) {
  auto inst = build(id, {});
  schematics::Bench& s = *inst.top;
  s.begin(in);
  while (s.clock().cycles() < c) {
    s.step_clock();
    for (const auto& [at, v] : reloads)
      if (s.clock().cycles() == at) s.begin(v);
  }
  return state_of(s);
}

// Clocks on either side of every snapshot kept, and the ends.
std::vector<std::uint64_t> around_snapshots(const step::TimeMachine& tm, std::uint64_t end) {
  std::vector<std::uint64_t> out{end - 1, 0, 1};
  for (const std::uint64_t s : tm.snapshot_clocks())
    for (const std::uint64_t c : {s + 1, s, s - 1})
      if (c <= end && s != 0) out.push_back(c);
  return out;
}

// Other inputs the bench takes (a random point of its sweep: another span
// length, other values), and the clocks they run; the same if it has none.
std::pair<schematics::Values, std::uint64_t> other_inputs(const std::string& id, const schematics::Values& in,
                                                          std::uint64_t n) {
  auto probe = build(id, {});
  for (schematics::Values v : probe.top->sweep_inputs(2, 5, {})) {
    default_inputs(*probe.top, v);
    if (v == in) continue;
    try {
      auto run = build(id, {});
      return {v, run.top->run(v)};
    } catch (const std::exception&) {}
  }
  return {in, n};
}

} // namespace

TEST_CASE("back and forward in time equal a fresh run to the same clock on every microcoded schematic") {
  std::vector<std::string> microcoded;
  std::size_t other = 0;
  for (const auto& e : schematics::catalogue()) {
    const std::string id = e.info.id;
    auto probe = build(id, {});
    if (probe.top->sequencer() == nullptr) continue;
    microcoded.push_back(id);
    CAPTURE(id);
    schematics::Values in;
    default_inputs(*probe.top, in);
    const std::uint64_t n = probe.top->run(in); // clocks of one computation
    const auto [in2, n2] = other_inputs(id, in, n);
    other += in2 != in;

    // (Snapshots every 5 clocks, 6 kept: thinned out on the way.)
    step::TimeMachine tm([id] { return build(id, {}); }, in, 5, 6);
    while (!tm.top().finished() || tm.clock() == 0) tm.step();
    REQUIRE(tm.clock() == n);
    tm.loaded(in2);
    tm.top().begin(in2); // as the session's load does after recording it
    const std::uint64_t end = n + n2 / 2 + 1;
    while (tm.clock() < end) tm.step();
    const Loads loads{{n, in2}};
    const State at_end = state_of(tm.top());
    CHECK(differs(at_end, fresh(id, in, loads, end)) == "");

    // Back to clocks before, at and after the second load and on either
    // side of each snapshot, then forward across it again (the recorded
    // load made again at clock n).
    const std::vector<std::uint64_t> kept = tm.snapshot_clocks();
    CHECK(kept.size() <= 6);
    CHECK(kept.front() == 0);
    CHECK(tm.snapshot_interval() >= 5);
    std::vector<std::uint64_t> clocks{0, 1, n / 2, n - 1, n, n + 1, end - 1};
    for (const std::uint64_t c : around_snapshots(tm, end)) clocks.push_back(c);
    for (const std::uint64_t c : clocks) {
      CAPTURE(c);
      tm.go_to(c);
      CHECK(differs(state_of(tm.top()), fresh(id, in, loads, c)) == "");
    }
    tm.go_to(1);
    tm.go_to(end);
    CHECK(differs(state_of(tm.top()), at_end) == "");

    // A new load after going back forks the history: the snapshots after
    // it go, and the state follows the new history. (At f the second
    // computation is done; the session had gone on past it.)
    const std::uint64_t f = n + n2 + 2, end2 = f + n + 3;
    tm.go_to(end2 + 11);
    tm.go_to(f);
    tm.loaded(in);
    tm.top().begin(in);
    for (const std::uint64_t s : tm.snapshot_clocks()) CHECK(s <= f);
    while (tm.clock() < end2) tm.step();
    const Loads forked{{n, in2}, {f, in}};
    CHECK(differs(state_of(tm.top()), fresh(id, in, forked, end2)) == "");
    for (const std::uint64_t c : {f + 1, f, f - 1, n + 1, n + n2, end2 - 2, end2 - 1}) {
      CAPTURE(c);
      tm.go_to(c);
      CHECK(differs(state_of(tm.top()), fresh(id, in, forked, c)) == "");
    }
  }
  // Every schematic but the combinational ones (fig2_4, h, fig2_8), most
  // with other inputs the second time.
  CHECK(other * 2 > microcoded.size());
  CHECK(microcoded == std::vector<std::string>{"fig2_5", "fig2_6", "fig2_7", "baseline_norm", "fig2_9a", "fig2_9b",
                                               "fig2_10", "fig3_2", "fig3_3", "fig3_5", "fig3_6", "fig3_7", "cosn",
                                               "lyon4", "lyon8", "schlick", "baseline_specular", "fig4_10"});
}
