// Snapshots: a simulator restored to a snapshot runs on exactly as it ran
// from where the snapshot was taken — every word, every clock — and comes
// back to it exactly after running on with other inputs; a snapshot of
// another netlist is refused. The expected words are those of the run that
// went on from the snapshot the first time, never the snapshot's own.
#include "blocks/benches/catalogue.hpp"
#include "blocks/primitives/accumulating_adder.hpp"
#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/counter.hpp"
#include "blocks/primitives/line_buffer.hpp"
#include "blocks/primitives/multiplier.hpp"
#include "blocks/primitives/prom.hpp"
#include "blocks/primitives/register.hpp"
#include "blocks/primitives/sink.hpp"
#include "hwsim/core/clock.hpp"
#include "tests/support/counting_top.hpp"

#include <doctest/doctest.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

using namespace hwsim;
using namespace hwsim::blocks;

namespace {

struct Input : Signal {
  Input(Module& m, std::string name, Format f) : Signal(m, std::move(name), f) { set_external(); }
};

std::vector<std::uint64_t> rom_words(std::uint64_t salt) {
  std::vector<std::uint64_t> w(16);
  for (std::size_t i = 0; i < w.size(); ++i) w[i] = (i * 37 + 11 + salt) & 0xff;
  return w;
}

// Every kind of registered state: registers, an accumulator, a counter
// addressing a PROM, a pipelined multiplier (its stages), a line buffer (a
// memory) and a sink (a record that grows).
struct Design : testing::TiedTop {
  Input x{*this, "x", Format::u(8, 0)};
  Input y{*this, "y", Format::u(4, 0)};
  Counter ct{*this, "CT", 4};
  Prom rom;
  Register rg{*this, "RG", Format::u(8, 0)};
  AccumulatingAdder acc{*this, "ACC", Format::u(8, 0)};
  Multiplier mul{
      *this, "MUL", Format::u(8, 0), Format::u(8, 0), Format::u(16, 0), Quant::round_half_even, Overflow::saturate, 2};
  LineBuffer lb{*this, "LB", Format::u(8, 0), 4};
  Sink out{*this, "OUT", Format::u(16, 0)};

  Design(Simulator& s, std::uint64_t salt = 0)
      : TiedTop(s), rom(*this, "ROM", Format::u(4, 0), Format::u(8, 0), rom_words(salt)) {
    count_up(ct, y);
    rom.addr(ct.q);
    every_edge(rg), rg.d(rom.data);
    acc.clk(clk), acc.d(rg.q), acc.ld(x), acc.load(zero.y), acc.clr(zero.y), acc.en(one.y), acc.sub(zero.y);
    mul.clk(clk), mul.a(acc.q), mul.b(x);
    lb.clk(clk), lb.waddr(ct.q), lb.wdata(acc.q), lb.we(one.y), lb.raddr(y);
    out.clk(clk), out.d(mul.p), out.valid(one.y);
    out.clear(1024);
  }
  // The host's inputs at clock k (other = true: another history).
  void drive(std::uint64_t k, bool other = false) {
    x.write(other ? (k * 91 + 5) & 0xff : (k * 13 + 7) & 0xff);
    y.write(other ? (k * 3) & 0xf : (k * 5 + 1) & 0xf);
  }
};

struct Frame {
  std::vector<std::uint64_t> words, record;
  std::uint64_t now, cycles;
  bool operator==(const Frame&) const = default;
};

Frame frame(Simulator& sim, Design& d) {
  Frame f{{}, d.out.words(), sim.now(), d.gen.cycles()};
  for (const Signal* s : sim.signals()) f.words.push_back(s->read());
  return f;
}

// Clocks from..from+m, the inputs written before each, every frame after.
std::vector<Frame> run(Simulator& sim, Design& d, std::uint64_t from, std::uint64_t m, bool other = false) {
  std::vector<Frame> out;
  for (std::uint64_t k = from; k < from + m; ++k) {
    d.drive(k, other);
    d.gen.step();
    out.push_back(frame(sim, d));
  }
  return out;
}

// A Design in its own simulator, elaborated.
struct Elaborated {
  Simulator sim;
  Design d;
  explicit Elaborated(Scheduling sch = Scheduling::levelised, std::uint64_t salt = 0) : sim(1000, sch), d(sim, salt) {
    sim.elaborate();
  }
};

} // namespace

TEST_CASE(
    "a restored simulator runs on bit for bit as it ran from the snapshot, and returns to it after other inputs") {
  for (const Scheduling sch : {Scheduling::levelised, Scheduling::delta, Scheduling::compiled}) {
    CAPTURE(static_cast<int>(sch));
    Elaborated e(sch);
    auto& [sim, d] = e;
    run(sim, d, 0, 37);
    const Snapshot snap = sim.snapshot();
    const Frame at = frame(sim, d);
    const std::vector<Frame> first = run(sim, d, 37, 50);
    REQUIRE(first.back().cycles == 87);
    REQUIRE(first.back().record.size() > at.record.size()); // the sink grew: there is a record to take back

    sim.restore(snap);
    CHECK(frame(sim, d) == at);
    CHECK(run(sim, d, 37, 50) == first);

    // Another history, then back: the snapshot's state exactly, and the
    // first history again from it.
    sim.restore(snap);
    const std::vector<Frame> other = run(sim, d, 37, 20, true);
    CHECK(other != std::vector<Frame>(first.begin(), first.begin() + 20));
    sim.restore(snap);
    CHECK(frame(sim, d) == at);
    CHECK(run(sim, d, 37, 50) == first);
  }
}

TEST_CASE("a snapshot keeps the host's writes not yet committed") {
  Elaborated e;
  auto& [sim, d] = e;
  run(sim, d, 0, 5);
  d.drive(5); // written, not settled: the next edge commits them
  const Snapshot snap = sim.snapshot();
  d.gen.step();
  const std::vector<Frame> first = run(sim, d, 6, 10);
  sim.restore(snap);
  d.gen.step();
  CHECK(run(sim, d, 6, 10) == first);
}

TEST_CASE("a snapshot restores into another simulator of the same netlist, and no other") {
  Elaborated ea;
  auto& [a, da] = ea;
  run(a, da, 0, 23);
  const Snapshot snap = a.snapshot();
  CHECK(snap.time() == a.now());
  CHECK(snap.bytes() > a.signals().size() * sizeof(std::uint64_t));
  const std::vector<Frame> first = run(a, da, 23, 30);

  Elaborated eb;
  eb.sim.restore(snap);
  CHECK(run(eb.sim, eb.d, 23, 30) == first);

  // The same blocks with other PROM contents, or another scheduling: refused.
  Elaborated other_prom(Scheduling::levelised, 1);
  CHECK_THROWS_WITH_AS(other_prom.sim.restore(snap), doctest::Contains("another netlist"), std::invalid_argument);
  Elaborated delta(Scheduling::delta);
  CHECK_THROWS_AS(delta.sim.restore(snap), std::invalid_argument);
  auto other = schematics::instantiate("fig3_5");
  CHECK_THROWS_AS(other.sim->restore(snap), std::invalid_argument);
}

TEST_CASE("a snapshot is refused before elaboration and a restore while a tracer records") {
  Simulator sim;
  Design d(sim);
  CHECK_THROWS_AS(sim.snapshot(), std::logic_error);
  sim.elaborate();
  const Snapshot snap = sim.snapshot();
  struct Count : Tracer {
    int samples = 0;
    void sample(std::uint64_t) override { ++samples; }
  } t;
  sim.add_tracer(t);
  CHECK_THROWS_WITH_AS(sim.restore(snap), doctest::Contains("tracer"), std::logic_error);
  sim.remove_tracer(t);
  sim.restore(snap);
  CHECK(sim.now() == snap.time());
}

TEST_CASE("a microcoded schematic restored to a snapshot runs its sequencer and PROM on bit for bit") {
  // Fig. 3.5: a sequencer stepping its microprogram's PROM, registers,
  // accumulators and a frame-buffer sink.
  auto inst = schematics::instantiate("fig3_5");
  schematics::Bench& b = *inst.top;
  schematics::Values in;
  for (const auto& p : b.ports())
    if (p.input) in[p.name] = p.example;
  b.begin(in);
  const auto words = [&] {
    std::vector<std::uint64_t> w;
    for (const Signal* s : inst.sim->signals()) w.push_back(s->read());
    return w;
  };
  for (int k = 0; k < 7; ++k) b.step_clock();
  REQUIRE(b.sequencer()->busy.bit());
  const Snapshot snap = inst.sim->snapshot();
  const std::vector<std::uint64_t> at = words();
  std::vector<std::vector<std::uint64_t>> first;
  while (!b.finished()) {
    b.step_clock();
    first.push_back(words());
  }
  const schematics::Values result = b.outputs();
  REQUIRE(first.size() > 3);

  inst.sim->restore(snap);
  CHECK(words() == at);
  std::vector<std::vector<std::uint64_t>> again;
  while (!b.finished()) {
    b.step_clock();
    again.push_back(words());
  }
  CHECK(again == first);
  CHECK(b.outputs() == result);
}
