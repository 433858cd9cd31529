// The kernel's contract: two-phase (non-blocking) updates, edge timing, delta
// cycles, elaboration checks, loop detection, determinism, the clock, and the
// order of timed events. Expected values are derived in the comments.
#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/counter.hpp"
#include "blocks/primitives/key_block.hpp"
#include "blocks/primitives/multiplexer.hpp"
#include "blocks/primitives/register.hpp"
#include "blocks/primitives/wired_shift.hpp"
#include "hwsim/core/clock.hpp"
#include "hwsim/trace/vcd.hpp"
#include "tests/support/counting_top.hpp"
#include "tests/support/hwsim_process.hpp"
#include "tests/support/testbench.hpp"

#if __has_include("tests/support/vcd_reader.hpp")
#include "tests/support/vcd_reader.hpp"
#define HWSIM_HAVE_VCD_READER 1
#endif

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace hwsim;
using namespace hwsim::blocks;

namespace {

using testing::drive;
using testing::Input;
using testing::raw;

// What elaborate() refuses the netlist with; a failure (`accepted` says of
// what) if it accepts it.
std::string elaboration_error(Simulator& sim, const char* accepted) {
  try {
    sim.elaborate();
  } catch (const ElaborationError& e) {
    return e.what();
  }
  FAIL(accepted);
  return {};
}

std::filesystem::path out_dir(const std::string& test) { return hwsim::testing::test_dir("kernel_test", test); }

using hwsim::testing::slurp;

// A process that drives `net` with a fixed word: a second, competing driver.
class Driver final : public Module {
public:
  Driver(Module& parent, std::string name, Signal& net, std::uint64_t bits)
      : Module(parent, std::move(name)), net_(net), bits_(bits) {
    process<&Driver::drive>(this, "drive").drives(net);
  }

private:
  void drive() { net_.write(bits_); }
  Signal& net_;
  std::uint64_t bits_;
};

// The deltas `action` takes.
template <class F> std::uint64_t deltas(Simulator& sim, F&& action) {
  const std::uint64_t d0 = sim.delta_count();
  action();
  return sim.delta_count() - d0;
}

// y = !in: bound to its own output it can never settle.
class Inverter final : public Module {
public:
  Inverter(Module& parent, std::string name)
      : Module(parent, std::move(name)), in(*this, "in", Format::bit()), y(*this, "y", Format::bit()) {
    process<&Inverter::eval>(this, "eval").sensitive(in).drives(y);
  }
  In in;
  Signal y;

private:
  void eval() { y.write(!in.bit()); }
};

// A two-input gate y = f(a, b), counting its evaluations.
class Gate final : public Module {
public:
  using Fn = bool (*)(bool, bool);
  Gate(Module& parent, std::string name, Fn f)
      : Module(parent, std::move(name)), a(*this, "a", Format::bit()), b(*this, "b", Format::bit()),
        y(*this, "y", Format::bit()), f_(f) {
    process<&Gate::eval>(this, "eval").sensitive(a).sensitive(b).drives(y);
  }
  In a, b;
  Signal y;
  int runs = 0;

private:
  void eval() {
    ++runs;
    y.write(f_(a.bit(), b.bit()));
  }
  Fn f_;
};

// A Gate's functions; a NAND bound to its own output is an inverter on
// itself once b = 1.
bool nand(bool a, bool b) { return !(a && b); }
bool exclusive_or(bool a, bool b) { return a != b; }

// Records (time, level) each time `clk` changes, and the time of each rise.
class EdgeLog final : public Module {
public:
  EdgeLog(Module& parent, std::string name) : Module(parent, std::move(name)), clk(*this, "clk", Format::bit()) {
    process<&EdgeLog::watch>(this, "watch").sensitive(clk);
    process<&EdgeLog::rise>(this, "rise", ProcessKind::clocked).on_rise(clk);
  }
  In clk;
  std::vector<std::pair<std::uint64_t, int>> changes;
  std::vector<std::uint64_t> rises;

private:
  void watch() { changes.emplace_back(sim().now(), clk.bit() ? 1 : 0); }
  void rise() { rises.push_back(sim().now()); }
};

struct ClockBench : Module {
  Signal clk{*this, "clk", Format::bit()};
  Clock gen;
  EdgeLog log{*this, "LOG"};
  ClockBench(Simulator& s, std::uint64_t period, std::int64_t phase)
      : Module(s, "top"), gen(*this, clk, period, phase) {
    log.clk(clk);
  }
};

// Two registers cross-coupled through multiplexers: sel = 0 loads a and b,
// sel = 1 makes RG1.d <- RG2.q and RG2.d <- RG1.q.
struct SwapBench : testing::TiedTop {
  Input sel{*this, "sel", Format::bit()};
  Input a{*this, "a", Format::u(8, 0)};
  Input b{*this, "b", Format::u(8, 0)};
  Multiplexer mx1{*this, "Mx1", Format::u(8, 0), 2};
  Multiplexer mx2{*this, "Mx2", Format::u(8, 0), 2};
  Register rg1{*this, "RG1", Format::u(8, 0)};
  Register rg2{*this, "RG2", Format::u(8, 0)};
  explicit SwapBench(Simulator& s) : TiedTop(s) {
    mx1.sel(sel);
    mx1.in(0)(a);
    mx1.in(1)(rg2.q);
    mx2.sel(sel);
    mx2.in(0)(b);
    mx2.in(1)(rg1.q);
    every_edge(rg1);
    every_edge(rg2);
    rg1.d(mx1.y);
    rg2.d(mx2.y);
  }
};

// x -> RG1 -> RG2 -> RG3.
struct ShiftBench : testing::TiedTop {
  Input x{*this, "x", Format::u(8, 0)};
  Register rg1{*this, "RG1", Format::u(8, 0)};
  Register rg2{*this, "RG2", Format::u(8, 0)};
  Register rg3{*this, "RG3", Format::u(8, 0)};
  explicit ShiftBench(Simulator& s) : TiedTop(s) {
    for (Register* r : {&rg1, &rg2, &rg3}) every_edge(*r);
    rg1.d(x);
    rg2.d(rg1.q);
    rg3.d(rg2.q);
  }
};

// x -> RG -> WiredShift(×2) -> KeyBlock -> Adder(+5 lsb): a register feeding a
// chain of three combinational blocks.
constexpr Format chain_in = Format::s(8, 4);
constexpr Format chain_out{8, 3, true}; // the lossless shift's format
struct ChainBench : testing::TiedTop {
  Constant five{*this, "C5", chain_out, 5};
  Input x{*this, "x", chain_in};
  Input open{*this, "open", Format::bit(), 1};
  Register rg{*this, "RG", chain_in};
  WiredShift ws{*this, "WS", chain_in, 1};
  KeyBlock bk{*this, "BK", chain_out};
  Adder sm{*this, "Sm", chain_out};
  explicit ChainBench(Simulator& s) : TiedTop(s) {
    every_edge(rg);
    rg.d(x);
    ws.x(rg.q);
    bk.d(ws.y);
    bk.open(open);
    sm.a(bk.y);
    sm.b(five.y);
    sm.cin(zero.y);
    sm.sub(zero.y);
  }
};

// Timed processes that log "name@time" each time they run.
class Recorder final : public Module {
public:
  explicit Recorder(Simulator& s) : Module(s, "top") {
    a = &process<&Recorder::run_a>(this, "a", ProcessKind::timed);
    b = &process<&Recorder::run_b>(this, "b", ProcessKind::timed);
    c = &process<&Recorder::run_c>(this, "c", ProcessKind::timed);
  }
  Process* a;
  Process* b;
  Process* c;
  std::vector<std::string> log;

private:
  void note(const char* n) { log.push_back(std::string(n) + "@" + std::to_string(sim().now())); }
  void run_a() { note("a"); }
  void run_b() { note("b"); }
  void run_c() { note("c"); }
};

// A timed process that, while it has runs `left`, logs "name@time" and hands
// over to its peer `delay` later.
class Pinger final : public Module {
public:
  Pinger(Module& parent, std::string name, std::vector<std::string>& log) : Module(parent, std::move(name)), log_(log) {
    self = &process<&Pinger::fire>(this, "fire", ProcessKind::timed);
  }
  Process* self;
  Pinger* peer = nullptr;
  std::uint64_t delay = 0;
  int left = 0;

private:
  void fire() {
    if (left <= 0) return; // the initialisation run, or spent
    log_.push_back(name() + "@" + std::to_string(sim().now()));
    --left;
    if (peer->left > 0) sim().schedule(*peer->self, sim().now() + delay);
  }
  std::vector<std::string>& log_;
};

// P and Q, handing over `delay` apart.
struct PingBench : Module {
  std::vector<std::string> log;
  Pinger p{*this, "P", log};
  Pinger q{*this, "Q", log};
  PingBench(Simulator& s, std::uint64_t delay) : Module(s, "top") {
    p.peer = &q;
    q.peer = &p;
    p.delay = q.delay = delay;
  }
};

// The log of a PingBench in `sim`, elaborated, `left` runs each, P scheduled
// at `start`, run until `until`.
std::vector<std::string> ping(Simulator& sim, int left, std::uint64_t delay, std::uint64_t start, std::uint64_t until) {
  PingBench t(sim, delay);
  sim.elaborate();
  t.p.left = t.q.left = left; // after elaboration's initialisation runs
  sim.schedule(*t.p.self, start);
  sim.run_until(until);
  return t.log;
}

} // namespace

// ---- two-phase update ---------------------------------------------------

TEST_CASE("two cross-coupled registers exchange their values on every edge") {
  Simulator sim;
  SwapBench t(sim);
  sim.elaborate();
  drive(sim, t.a, 0x5A);
  drive(sim, t.b, 0xC3);
  t.gen.step();
  REQUIRE(t.rg1.q.read() == 0x5A);
  REQUIRE(t.rg2.q.read() == 0xC3);

  drive(sim, t.sel, 1);
  // Had either register seen the other's new value, both would end equal.
  for (int edge = 1; edge <= 4; ++edge) {
    t.gen.step();
    const bool swapped = edge % 2 == 1;
    CHECK(t.rg1.q.read() == (swapped ? 0xC3u : 0x5Au));
    CHECK(t.rg2.q.read() == (swapped ? 0x5Au : 0xC3u));
  }
}

TEST_CASE("a register chain moves each word exactly one stage per edge") {
  Simulator sim;
  ShiftBench t(sim);
  sim.elaborate();
  const unsigned in[] = {11, 22, 33, 44, 55};
  for (int k = 0; k < 5; ++k) {
    drive(sim, t.x, in[k]);
    t.gen.step();
    CHECK(t.rg1.q.read() == in[k]);
    CHECK(t.rg2.q.read() == (k >= 1 ? in[k - 1] : 0u));
    CHECK(t.rg3.q.read() == (k >= 2 ? in[k - 2] : 0u));
  }
}

// ---- edge commits --------------------------------------------------------

namespace {

// CT counts up every edge and RG1 holds CT's count of the edge before; CT's
// parallel-load input reads RG1 (never loaded: load = 0, but declared), so
// the two read each other's outputs on the edge: a cycle. RG2 holds RG1's
// word of the edge before, off the cycle.
struct CycleBench : testing::TiedTop {
  Counter ct{*this, "CT", 8};
  Register rg1{*this, "RG1", Format::u(8, 0)};
  Register rg2{*this, "RG2", Format::u(8, 0)};
  explicit CycleBench(Simulator& s) : TiedTop(s) {
    count_up(ct, rg1.q);
    every_edge(rg1);
    every_edge(rg2);
    rg1.d(ct.q);
    rg2.d(rg1.q);
  }
};

// A clocked process that does not say what it reads.
class Undeclared final : public Module {
public:
  Undeclared(Module& parent, std::string name) : Module(parent, std::move(name)), clk(*this, "clk", Format::bit()) {
    process<&Undeclared::rise>(this, "rise", ProcessKind::clocked).on_rise(clk);
  }
  In clk;
  int rises = 0;

private:
  void rise() { ++rises; }
};

} // namespace

TEST_CASE("a register chain commits at the edge, each stage run before the one it reads") {
  // RG2 reads RG1.q and RG3 reads RG2.q: run in the order RG3, RG2, RG1,
  // each reads the word from before the edge with every output committed as
  // written (the chain test above checks the words).
  Simulator sim;
  ShiftBench t(sim);
  sim.elaborate();
  const auto& c = sim.schedule_stats().clocks;
  REQUIRE(c.size() == 1);
  CHECK(c[0].edge_committed == 3);
  CHECK(c[0].two_phase == 0);
  CHECK(sim.schedule_stats().edge_commits_off.empty());
  const unsigned in[] = {11, 22, 33};
  for (int k = 0; k < 3; ++k) {
    drive(sim, t.x, in[k]);
    t.gen.step();
  }
  CHECK(t.rg1.q.read() == 33);
  CHECK(t.rg2.q.read() == 22);
  CHECK(t.rg3.q.read() == 11);
}

TEST_CASE("outputs read around a cycle of clocked processes stay two-phase; the rest commit at the edge") {
  // After k edges: CT = k, RG1 = k − 1, RG2 = k − 2 (from k = 2). The edge
  // runs CT, RG1, RG2 (declaration order: the cycle gives no order, and RG2's
  // read of the two-phase RG1.q none); had CT.q committed as written, RG1
  // would load CT's new count, k.
  for (const bool edge_commits : {true, false}) {
    CAPTURE(edge_commits);
    Simulator sim;
    sim.set_edge_commits(edge_commits);
    CycleBench t(sim);
    sim.elaborate();
    const auto& c = sim.schedule_stats().clocks;
    REQUIRE(c.size() == 1);
    CHECK(c[0].edge_committed == (edge_commits ? 1u : 0u)); // RG2.q
    CHECK(c[0].two_phase == (edge_commits ? 2u : 3u));      // CT.q and RG1.q
    for (unsigned k = 1; k <= 5; ++k) {
      t.gen.step();
      CHECK(t.ct.q.read() == k);
      CHECK(t.rg1.q.read() == k - 1);
      CHECK(t.rg2.q.read() == (k >= 2 ? k - 2 : 0u));
    }
  }
}

TEST_CASE("a clocked process that does not declare its reads keeps its edge two-phase, and describe says why") {
  struct Top : ShiftBench {
    Undeclared u{*this, "U"};
    explicit Top(Simulator& s) : ShiftBench(s) { u.clk(clk); }
  };
  Simulator sim;
  Top t(sim);
  sim.elaborate();
  const auto& st = sim.schedule_stats();
  REQUIRE(st.clocks.size() == 1);
  CHECK(st.clocks[0].edge_committed == 0);
  CHECK(st.clocks[0].two_phase == 3);
  CHECK(st.edge_commits_off == "top.U (process rise) does not declare what it reads");
  drive(sim, t.x, 5);
  t.gen.step(2);
  CHECK(t.rg1.q.read() == 5);
  CHECK(t.rg3.q.read() == 0);
  CHECK(t.u.rises == 2);
}

#ifndef NDEBUG
namespace {
// A register that reads `d` and `peek` on its edge but declares only `d`;
// or, with `late`, declares both and reads q after writing it.
class Sloppy final : public Module {
public:
  Sloppy(Module& parent, std::string name, bool late)
      : Module(parent, std::move(name)), clk(*this, "clk", Format::bit()), d(*this, "d", Format::u(8, 0)),
        peek(*this, "peek", Format::u(8, 0)), q(*this, "q", Format::u(8, 0)), late_(late) {
    auto& p = process<&Sloppy::tick>(this, "tick", ProcessKind::clocked).on_rise(clk).reads(d).drives(q);
    if (late) p.reads(peek).reads(q);
  }
  In clk, d, peek;
  Signal q;

private:
  void tick() {
    q.write(d.read() + peek.read());
    if (late_) q.write(q.read() + 1);
  }
  bool late_;
};
struct SloppyBench : Module {
  Signal clk{*this, "clk", Format::bit()};
  Clock gen{*this, clk};
  Input x{*this, "x", Format::u(8, 0)};
  Input y{*this, "y", Format::u(8, 0)};
  Sloppy s;
  SloppyBench(Simulator& sim, bool late) : Module(sim, "top"), s(*this, "S", late) {
    s.clk(clk);
    s.d(x);
    s.peek(y);
  }
};
} // namespace

TEST_CASE("debug builds: a clocked process reading what it did not declare, or an output after writing it, throws") {
  for (const Scheduling mode : {Scheduling::delta, Scheduling::levelised}) {
    CAPTURE(static_cast<int>(mode));
    {
      Simulator sim(1000, mode);
      SloppyBench t(sim, false);
      sim.elaborate();
      CHECK_THROWS_WITH_AS(t.gen.step(), "top.S (process tick) reads top.y without declaring it (Process::reads)",
                           std::logic_error);
    }
    {
      Simulator sim(1000, mode);
      SloppyBench t(sim, true);
      sim.elaborate();
      CHECK_THROWS_WITH_AS(t.gen.step(),
                           "top.S (process tick) reads top.S.q after writing it on the same edge (it declares its "
                           "reads, so it must read each before writing it)",
                           std::logic_error);
    }
  }
}
#endif

TEST_CASE("the delta schedule keeps every clocked output two-phase") {
  Simulator sim(1000, Scheduling::delta);
  ShiftBench t(sim);
  sim.elaborate();
  REQUIRE(sim.schedule_stats().clocks.size() == 1);
  CHECK(sim.schedule_stats().clocks[0].edge_committed == 0);
  CHECK(sim.schedule_stats().clocks[0].two_phase == 3);
}

TEST_CASE("a register's output changes at the rising edge and not before, nor on the falling edge") {
  Simulator sim;
  ShiftBench t(sim);
  sim.elaborate();
  drive(sim, t.x, 42);
  // Default clock: period 10000 ps, rising edges at 5000 + k·10000, falling
  // edges half a period after each rise.
  REQUIRE(t.gen.next_rise() == 5000);
  sim.run_until(4999);
  CHECK(sim.now() == 4999);
  CHECK(t.rg1.q.read() == 0);
  t.gen.step();
  CHECK(sim.now() == 5000);
  CHECK(t.clk.read() == 1);
  CHECK(t.rg1.q.read() == 42);

  drive(sim, t.x, 7);
  sim.run_until(10000); // the falling edge
  CHECK(t.clk.read() == 0);
  CHECK(t.rg1.q.read() == 42);
  sim.run_until(14999);
  CHECK(t.rg1.q.read() == 42);
  t.gen.step();
  CHECK(sim.now() == 15000);
  CHECK(t.rg1.q.read() == 7);
  CHECK(t.rg2.q.read() == 42);
}

// ---- delta cycles -------------------------------------------------------

TEST_CASE("a chain of three combinational blocks settles within the edge's time step, one delta per stage") {
  Simulator sim(1000, Scheduling::delta);
  ChainBench t(sim);
  sim.elaborate();

  // x = 19/16. The register's d does not wake it, so the only delta is the
  // one that commits x.
  CHECK(deltas(sim, [&] { drive(sim, t.x, 19); }) == 1);
  CHECK(raw(t.rg.q) == 0);

  // Writing the value a net already holds queues nothing: no delta at all.
  CHECK(deltas(sim, [&] { drive(sim, t.x, 19); }) == 0);

  // The edge at 5000: (1) clock writes clk; (2) RG ticks; (3) WS; (4) BK;
  // (5) Sm. Five deltas, all at time 5000.
  CHECK(deltas(sim, [&] { t.gen.step(); }) == 5);
  CHECK(sim.now() == 5000);
  CHECK(raw(t.rg.q) == 19);
  CHECK(raw(t.ws.y) == 19); // same bits, value ×2: 19/8
  CHECK(raw(t.bk.y) == 19);
  CHECK(raw(t.sm.sum) == 19 + 5); // 19/8 + 5/8 = 3
  CHECK(t.sm.sum.to_double() == 3.0);

  // The falling edge wakes nobody: one delta for the clock alone.
  CHECK(deltas(sim, [&] { sim.run_until(10000); }) == 1);

  // Closing the key block: (1) commit open; (2) BK -> 0; (3) Sm -> 5.
  CHECK(deltas(sim, [&] { drive(sim, t.open, 0); }) == 3);
  CHECK(raw(t.bk.y) == 0);
  CHECK(raw(t.sm.sum) == 5);
  CHECK(sim.now() == 10000);

  // With the key closed the edge stops at BK: (1) clk; (2) RG; (3) WS;
  // (4) BK runs and changes nothing — still a delta; Sm never runs.
  drive(sim, t.x, 40);
  CHECK(deltas(sim, [&] { t.gen.step(); }) == 4);
  CHECK(sim.now() == 15000);
  CHECK(raw(t.ws.y) == 40);
  CHECK(raw(t.sm.sum) == 5);
}

// ---- the levelised schedule ---------------------------------------------

TEST_CASE("levelised, the chain settles in one static pass after the register's delta") {
  Simulator sim; // levelised is the default
  ChainBench t(sim);
  sim.elaborate();
  REQUIRE(sim.scheduling() == Scheduling::levelised);
  // Static: the constants ONE, ZERO, C5 and WS (level 0: driven by nothing
  // combinational), BK (1), Sm (2). RG is clocked, the clock timed.
  CHECK(sim.schedule_stats().static_processes == 6);
  CHECK(sim.schedule_stats().levels == 3);
  CHECK(sim.schedule_stats().in_loops.empty());

  CHECK(deltas(sim, [&] { drive(sim, t.x, 19); }) == 1); // commits x; nothing static reads it
  CHECK(raw(t.rg.q) == 0);

  // The edge: (1) the clock writes clk; (2) RG ticks; then one pass runs WS,
  // BK and Sm in that order and counts as one delta: three, not five.
  CHECK(deltas(sim, [&] { t.gen.step(); }) == 3);
  CHECK(raw(t.ws.y) == 19);
  CHECK(raw(t.bk.y) == 19);
  CHECK(raw(t.sm.sum) == 19 + 5);

  // The falling edge: the clock's delta; no static reader, so no pass.
  CHECK(deltas(sim, [&] { sim.run_until(10000); }) == 1);

  // Closing the key block: (1) commit open; the pass runs BK, then Sm.
  CHECK(deltas(sim, [&] { drive(sim, t.open, 0); }) == 2);
  CHECK(raw(t.bk.y) == 0);
  CHECK(raw(t.sm.sum) == 5);

  // Key closed: BK's output does not change, so Sm is never marked.
  drive(sim, t.x, 40);
  t.gen.step();
  CHECK(raw(t.ws.y) == 40);
  CHECK(raw(t.bk.y) == 0);
  CHECK(raw(t.sm.sum) == 5);
}

namespace {

// x and x delayed through two inverters into one XOR: reconvergent paths of
// unequal depth, so under delta cycles the XOR sees x change before its
// copy does and glitches.
struct DiamondBench : Module {
  Input x{*this, "x", Format::bit()};
  Inverter i1{*this, "I1"};
  Inverter i2{*this, "I2"};
  Gate xr{*this, "X", exclusive_or};
  explicit DiamondBench(Simulator& s) : Module(s, "top") {
    i1.in(x);
    i2.in(i1.y);
    xr.a(x);
    xr.b(i2.y);
  }
};

// Records every change of the signals it watches: (time, path, bits).
class ChangeLog final : public Tracer {
public:
  ChangeLog(Simulator& sim, std::vector<const Signal*> watch) : sim_(sim), watch_(std::move(watch)) {
    for (const Signal* s : watch_) last_.push_back(s->read());
    sim.add_tracer(*this);
  }
  ~ChangeLog() override { sim_.remove_tracer(*this); }
  void sample(std::uint64_t t) override {
    for (std::size_t i = 0; i < watch_.size(); ++i)
      if (watch_[i]->read() != last_[i]) {
        last_[i] = watch_[i]->read();
        log.push_back(fmt::format("{}:{}={}", t, watch_[i]->path(), last_[i]));
      }
  }
  std::vector<std::string> log;

private:
  Simulator& sim_;
  std::vector<const Signal*> watch_;
  std::vector<std::uint64_t> last_;
};

} // namespace

TEST_CASE("levelised, reconvergent paths evaluate their meeting point once and it does not glitch") {
  for (const Scheduling mode : {Scheduling::delta, Scheduling::levelised}) {
    CAPTURE(static_cast<int>(mode));
    Simulator sim(1000, mode);
    DiamondBench t(sim);
    sim.elaborate();
    REQUIRE(t.xr.y.read() == 0); // x = 0: I2.y = 0, 0 XOR 0
    sim.mark_traced(t.xr.y);
    sim.mark_traced(t.i2.y);
    ChangeLog log(sim, {&t.xr.y, &t.i2.y});
    const int r0 = t.xr.runs;
    const std::uint64_t d0 = sim.delta_count();
    drive(sim, t.x, 1);
    std::vector<std::string> listed;
    for (const Signal* c : sim.traced_changes()) listed.push_back(c->path());
    CHECK(t.i2.y.read() == 1);
    CHECK(t.xr.y.read() == 0);
    if (mode == Scheduling::delta) {
      // (1) commit x; (2) I1 and X run, X sees x = 1, I2.y = 0 and writes 1;
      // (3) I2 runs; (4) X runs again, writes 0 — the glitch.
      CHECK(t.xr.runs - r0 == 2);
      CHECK(sim.delta_count() - d0 == 4);
      CHECK(listed == std::vector<std::string>{"top.X.y", "top.I2.y"}); // X.y changed and back
    } else {
      // (1) commit x; the pass: I1 (level 0), I2 (1), X (2) once, on settled inputs.
      CHECK(t.xr.runs - r0 == 1);
      CHECK(sim.delta_count() - d0 == 2);
      CHECK(sim.schedule_stats().levels == 3);
      CHECK(listed == std::vector<std::string>{"top.I2.y"});
    }
    // Either way the step's one change is I2.y's.
    sim.sample_tracers();
    CHECK(log.log == std::vector<std::string>{"0:top.I2.y=1"});
  }
}

namespace {

// An inverter that logs its name each time it runs.
class LoggingInverter final : public Module {
public:
  LoggingInverter(Module& parent, std::string name, std::vector<std::string>& log)
      : Module(parent, name), in(*this, "in", Format::bit()), y(*this, "y", Format::bit()), log_(log),
        label_(std::move(name)) {
    process<&LoggingInverter::eval>(this, "eval").sensitive(in).drives(y);
  }
  In in;
  Signal y;

private:
  void eval() {
    log_.push_back(label_);
    y.write(!in.bit());
  }
  std::vector<std::string>& log_;
  std::string label_;
};

// Declared R, A1, A2, B1, B2, D: two chains x → A1 → A2 and x → B1 → B2,
// and R reading D, declared before it.
struct ChainsBench : Module {
  std::vector<std::string> log;
  Input x{*this, "x", Format::bit()};
  LoggingInverter r{*this, "R", log}, a1{*this, "A1", log}, a2{*this, "A2", log}, b1{*this, "B1", log},
      b2{*this, "B2", log}, d{*this, "D", log};
  explicit ChainsBench(Simulator& s) : Module(s, "top") {
    r.in(d.y);
    a1.in(x);
    a2.in(a1.y);
    b1.in(x);
    b2.in(b1.y);
    d.in(x);
  }
};

} // namespace

TEST_CASE("the static order keeps declaration order wherever the dependencies allow") {
  // Ready at the start: A1, B1, D (the others wait for their driver). The
  // earliest declared ready process goes next: A1, which readies A2 (declared
  // before B1), then B1, B2, D, and R once D is placed. By level alone it
  // would be A1 B1 D (level 0), then R A2 B2 (level 1).
  const std::vector<std::string> expected{"A1", "A2", "B1", "B2", "D", "R"};
  Simulator sim;
  ChainsBench t(sim);
  sim.elaborate();
  CHECK(t.log == expected); // initialisation runs the static order once
  CHECK(sim.schedule_stats().static_processes == 6);
  CHECK(sim.schedule_stats().levels == 2);
  t.log.clear();
  drive(sim, t.x, 1); // every inverter's input changes: one pass runs all six
  CHECK(t.log == expected);
  CHECK(t.r.y.read() == 1);  // x = 1: D.y = 0, R.y = 1
  CHECK(t.a2.y.read() == 1); // A1.y = 0, A2.y = 1
}

namespace {

// An SR latch of two cross-coupled NANDs — a loop, left to delta cycles —
// between statically scheduled inverters: s and r (active high) in, q out
// through a third inverter (nq = !q).
struct LatchBench : Module {
  Input s{*this, "s", Format::bit(), 1}; // set at the start, so the latch starts settled
  Input r{*this, "r", Format::bit()};
  Inverter is{*this, "IS"};
  Inverter ir{*this, "IR"};
  Gate g1{*this, "G1", nand}; // q = !(s_n & q_n)
  Gate g2{*this, "G2", nand}; // q_n = !(r_n & q)
  Inverter iq{*this, "IQ"};
  explicit LatchBench(Simulator& sim) : Module(sim, "top") {
    half(is, s, g1, g2.y);
    half(ir, r, g2, g1.y);
    iq.in(g1.y);
  }
  // One half of the latch: g = !(!in & other), the other half's output.
  static void half(Inverter& inv, const Signal& in, Gate& g, const Signal& other) {
    inv.in(in);
    g.a(inv.y);
    g.b(other);
  }
};

} // namespace

TEST_CASE("levelised, a loop keeps delta cycles between statically scheduled logic, with the same results") {
  Simulator ref(1000, Scheduling::delta);
  Simulator lev;
  LatchBench a(ref), b(lev);
  ref.elaborate();
  lev.elaborate();
  CHECK(lev.schedule_stats().static_processes == 3);
  CHECK(lev.schedule_stats().in_loops == std::vector<std::string>{"top.G1 (process eval)", "top.G2 (process eval)"});
  CHECK(ref.schedule_stats().static_processes == 0);

  // (s, r) → q: set, hold, reset, hold, set.
  const int steps[][3] = {{1, 0, 1}, {0, 0, 1}, {0, 1, 0}, {0, 0, 0}, {1, 0, 1}, {0, 0, 1}};
  for (const auto& st : steps) {
    for (auto [sim, t] : {std::pair{&ref, &a}, std::pair{&lev, &b}}) {
      t->s.write(static_cast<std::uint64_t>(st[0]));
      t->r.write(static_cast<std::uint64_t>(st[1]));
      sim->settle();
      CHECK(t->g1.y.read() == static_cast<std::uint64_t>(st[2]));
      CHECK(t->g2.y.read() == static_cast<std::uint64_t>(!st[2]));
      CHECK(t->iq.y.read() == static_cast<std::uint64_t>(!st[2]));
    }
  }
}

TEST_CASE("levelised, a clock gated by combinational logic still clocks its register") {
  // clk through a key block (a static process) into RG's clock: a statically
  // driven signal with a rising-edge reader. RG loads only while en = 1.
  struct Top : testing::TiedTop {
    Input en{*this, "en", Format::bit()};
    Input x{*this, "x", Format::u(8, 0)};
    KeyBlock gate{*this, "GATE", Format::bit()};
    Register rg{*this, "RG", Format::u(8, 0)};
    explicit Top(Simulator& s) : TiedTop(s) {
      gate.d(clk);
      gate.open(en);
      rg.clk(gate.y);
      rg.d(x);
      rg.en(one.y);
      rg.clr(zero.y);
    }
  };
  for (const Scheduling mode : {Scheduling::delta, Scheduling::levelised}) {
    CAPTURE(static_cast<int>(mode));
    Simulator sim(1000, mode);
    Top t(sim);
    sim.elaborate();
    drive(sim, t.x, 7);
    t.gen.step(); // gate closed: no edge reaches RG
    CHECK(t.rg.q.read() == 0);
    sim.run_until(t.gen.next_rise() - 1); // past the falling edge
    drive(sim, t.en, 1);
    t.gen.step();
    CHECK(t.rg.q.read() == 7);
    sim.run_until(t.gen.next_rise() - 1);
    drive(sim, t.x, 9);
    t.gen.step();
    CHECK(t.rg.q.read() == 9);
  }
}

// ---- elaboration errors -------------------------------------------------

TEST_CASE("an unbound input is an elaboration error naming the port") {
  Simulator sim;
  struct Top : testing::TiedTop {
    Register rg{*this, "RG", Format::u(4, 0)};
    explicit Top(Simulator& s) : TiedTop(s) {
      every_edge(rg); // rg.d left unbound
    }
  } t(sim);
  CHECK(elaboration_error(sim, "elaborate() accepted an unbound input") ==
        "elaboration failed (1 problem):\n  top.RG.d: input is not bound");
  CHECK_FALSE(sim.elaborated());
}

TEST_CASE("an input bound to a signal of another format is an elaboration error naming both") {
  Simulator sim;
  struct Top : Module {
    Input x{*this, "x", Format::s(8, 4)};
    Input y{*this, "y", Format::s(18, 16)};
    Constant zero{*this, "ZERO", Format::bit(), 0};
    Adder sm{*this, "Sm", Format::s(18, 16)};
    explicit Top(Simulator& s) : Module(s, "top") {
      sm.a(x); // s4.4 into an s2.16 port
      sm.b(y);
      sm.cin(zero.y);
      sm.sub(zero.y);
    }
  } t(sim);
  CHECK(elaboration_error(sim, "elaborate() accepted a format mismatch") ==
        "elaboration failed (1 problem):\n  top.Sm.a: expects s2.16 but is bound to top.x (s4.4)");
}

TEST_CASE("two processes driving one signal is an elaboration error naming both drivers") {
  Simulator sim;
  struct Top : Module {
    Signal net{*this, "net", Format::u(4, 0)};
    Driver d1{*this, "D1", net, 3};
    Driver d2{*this, "D2", net, 5};
    explicit Top(Simulator& s) : Module(s, "top") {}
  } t(sim);
  CHECK(elaboration_error(sim, "elaborate() accepted two drivers") ==
        "elaboration failed (1 problem):\n  top.net: driven by both top.D1 (process drive) and top.D2 (process drive)");
}

TEST_CASE("a signal that is read but driven by nothing is an elaboration error naming the reader") {
  Simulator sim;
  struct Top : Module {
    Signal x{*this, "x", Format::bit()}; // neither external nor driven
    KeyBlock bk{*this, "BK", Format::u(4, 0)};
    Input d{*this, "d", Format::u(4, 0)};
    explicit Top(Simulator& s) : Module(s, "top") {
      bk.d(d);
      bk.open(x);
    }
  } t(sim);
  CHECK(elaboration_error(sim, "elaborate() accepted an undriven net") ==
        "elaboration failed (1 problem):\n  top.x: read by top.BK.open but has no driver");
}

TEST_CASE("elaboration lists every problem of the netlist in one error") {
  Simulator sim;
  struct Top : Module {
    Signal clk{*this, "clk", Format::bit()};
    Clock gen{*this, clk};
    Constant zero{*this, "ZERO", Format::bit(), 0};
    Register rg{*this, "RG", Format::u(4, 0)}; // en unbound
    Input x{*this, "x", Format::s(8, 4)};
    Adder sm{*this, "Sm", Format::s(18, 16)}; // a gets an s4.4
    Signal net{*this, "net", Format::u(4, 0)};
    Driver d1{*this, "D1", net, 1};
    Driver d2{*this, "D2", net, 2}; // second driver of net
    Input ext{*this, "ext", Format::u(4, 0)};
    Driver d3{*this, "D3", ext, 3};                    // drives an external net
    Signal orphan{*this, "orphan", Format::s(18, 16)}; // read by Sm.b, undriven
    explicit Top(Simulator& s) : Module(s, "top") {
      rg.clk(clk);
      rg.d(net);
      rg.clr(zero.y);
      sm.a(x);
      sm.b(orphan);
      sm.cin(zero.y);
      sm.sub(zero.y);
    }
  } t(sim);
  const std::string msg = elaboration_error(sim, "elaborate() accepted a netlist with five problems");
  REQUIRE_FALSE(msg.empty());
  const std::vector<std::string> expected = {
      "elaboration failed (5 problems):",
      "top.RG.en: input is not bound",
      "top.Sm.a: expects s2.16 but is bound to top.x (s4.4)",
      "top.net: driven by both top.D1 (process drive) and top.D2 (process drive)",
      "top.ext: driven both from outside and by top.D3 (process drive)",
      "top.orphan: read by top.Sm.b but has no driver",
  };
  std::vector<std::string> lines;
  std::istringstream in(msg);
  for (std::string line; std::getline(in, line);) lines.push_back(line.rfind("  ", 0) == 0 ? line.substr(2) : line);
  CHECK(lines.size() == expected.size());
  for (const auto& e : expected) {
    INFO("missing line: " << e << "\nin:\n" << msg);
    CHECK(std::find(lines.begin(), lines.end(), e) != lines.end());
  }
}

TEST_CASE("a netlist is elaborated once and frozen afterwards") {
  Simulator sim;
  ShiftBench t(sim);
  sim.elaborate();
  CHECK(sim.elaborated());
  CHECK_THROWS_AS(sim.elaborate(), ElaborationError);
  CHECK_THROWS_AS(Constant(t, "LATE", Format::bit(), 1), ElaborationError);
}

// ---- combinational loops ------------------------------------------------

TEST_CASE("an inverter feeding itself is a combinational loop naming exactly its net") {
  Simulator sim(10);
  struct Top : Module {
    Inverter inv{*this, "INV"};
    explicit Top(Simulator& s) : Module(s, "top") { inv.in(inv.y); }
  } t(sim);
  try {
    sim.elaborate();
    FAIL("an oscillating inverter settled");
  } catch (const CombinationalLoopError& e) {
    CHECK(e.signals == std::vector<std::string>{"top.INV.y"});
    CHECK(std::string(e.what()).find("10 delta cycles") != std::string::npos);
    CHECK(std::string(e.what()).find("top.INV.y") != std::string::npos);
  }
  // Each delta toggles y and wakes the inverter again: the limit is reached
  // at exactly 10 deltas.
  CHECK(sim.delta_count() == 10);
}

TEST_CASE("a loop closed at run time throws after the delta limit and can be broken again") {
  Simulator sim(20);
  struct Top : Module {
    Input en{*this, "en", Format::bit()};
    Gate g{*this, "G", nand};
    explicit Top(Simulator& s) : Module(s, "top") {
      g.a(g.y);
      g.b(en);
    }
  } t(sim);
  sim.elaborate();
  REQUIRE(t.g.y.read() == 1); // en = 0: a stable 1

  const std::uint64_t d0 = sim.delta_count();
  t.en.write(1);
  try {
    sim.settle();
    FAIL("the loop settled");
  } catch (const CombinationalLoopError& e) {
    // en changed in the first delta only; y kept changing to the end.
    CHECK(e.signals == std::vector<std::string>{"top.G.y"});
  }
  CHECK(sim.delta_count() - d0 == 20);
  // Delta 1 commits en, delta k ≥ 2 sets y to k mod 2: y = 0 after delta 20.
  CHECK(t.g.y.read() == 0);

  // Opening the loop again lets the gate evaluate: y = !(y & 0) = 1.
  drive(sim, t.en, 0);
  CHECK(t.g.y.read() == 1);
}

// ---- determinism --------------------------------------------------------

namespace {

std::string traced_run(const std::filesystem::path& file, Scheduling mode = Scheduling::levelised) {
  Simulator sim(1000, mode);
  ChainBench t(sim);
  sim.elaborate();
  VcdWriter vcd(sim, file.string());
  for (int k = 0; k < 8; ++k) {
    t.x.write_raw(k * 37 - 100);
    t.open.write(k % 3 != 0);
    sim.settle();
    sim.sample_tracers();
    t.gen.step();
  }
  vcd.close();
  return slurp(file);
}

} // namespace

TEST_CASE("the same netlist run twice writes byte-identical VCD text") {
  const auto dir = out_dir("determinism");
  const std::string first = traced_run(dir / "first.vcd");
  const std::string second = traced_run(dir / "second.vcd");
  CHECK(first.size() > 500);
  CHECK(first.find("#75000\n") != std::string::npos); // the eighth edge
  CHECK(first == second);
  // The delta-cycle schedule settles to the same values at every step.
  CHECK(traced_run(dir / "delta.vcd", Scheduling::delta) == first);
#ifdef HWSIM_HAVE_VCD_READER
  CHECK_NOTHROW(testing::parse_vcd(first));
#endif
}

// ---- inline clock edges -------------------------------------------------

namespace {

// Logs the rising edges its two clocked processes see, in the order they run.
class RiseOrder final : public Module {
public:
  RiseOrder(Module& parent, std::string name) : Module(parent, std::move(name)), clk(*this, "clk", Format::bit()) {
    process<&RiseOrder::first>(this, "first", ProcessKind::clocked).on_rise(clk);
    process<&RiseOrder::second>(this, "second", ProcessKind::clocked).on_rise(clk);
  }
  In clk;
  std::vector<std::string> log;

private:
  void first() { log.push_back(fmt::format("first@{}", sim().now())); }
  void second() { log.push_back(fmt::format("second@{}", sim().now())); }
};

struct EdgeRun {
  std::string vcd;
  std::uint64_t deltas = 0, direct_edges = 0;
  std::vector<std::string> order;
  std::uint64_t rg1 = 0, rg2 = 0;
};

// SwapBench with every signal traced, twelve clocks; the host writes a
// before every falling edge, and every fourth clock writes b after the fall,
// before the rising edge.
EdgeRun swap_run(const std::filesystem::path& file, Scheduling mode, bool inline_edges) {
  Simulator sim(1000, mode);
  sim.set_inline_clock_edges(inline_edges);
  SwapBench t(sim);
  RiseOrder order(t, "ORD");
  order.clk(t.clk);
  sim.elaborate();
  VcdWriter vcd(sim, file.string());
  for (std::uint64_t k = 0; k < 12; ++k) {
    t.a.write(0x11 * (k + 1));
    t.sel.write(k % 3 == 2);
    if (k % 4 == 3) {
      sim.run_until(t.gen.next_rise() - 1);
      t.b.write(0x30 + k);
    }
    t.gen.step();
  }
  vcd.close();
  return {slurp(file), sim.delta_count(), sim.direct_edge_count(), order.log, t.rg1.q.read(), t.rg2.q.read()};
}

} // namespace

TEST_CASE("clock edges run inline give the generic step's VCD, deltas and order of processes") {
  const auto dir = out_dir("inline_edges");
  for (const Scheduling mode : {Scheduling::delta, Scheduling::levelised}) {
    CAPTURE(static_cast<int>(mode));
    const std::string tag = mode == Scheduling::delta ? "delta" : "levelised";
    const EdgeRun on = swap_run(dir / (tag + "-inline.vcd"), mode, true);
    const EdgeRun off = swap_run(dir / (tag + "-generic.vcd"), mode, false);
    CHECK(on.vcd.size() > 500);
    CHECK(on.vcd == off.vcd);
    CHECK(on.deltas == off.deltas);
    CHECK(on.order == off.order);
    CHECK(on.rg1 == off.rg1);
    CHECK(on.rg2 == off.rg2);
    // Twelve rising edges, each logged first then second.
    REQUIRE(on.order.size() == 24);
    CHECK(on.order[0] == "first@5000");
    CHECK(on.order[1] == "second@5000");
    CHECK(on.order[23] == "second@115000");
    // Direct edges: the 11 falling edges (a pending write commits in the
    // clock's delta) and the rising edges with no write waiting: not clock
    // 0 (a is written first) nor clocks 3, 7, 11 (b written after the
    // fall): 11 + 8. The generic step commits none directly.
    CHECK(on.direct_edges == 19);
    CHECK(off.direct_edges == 0);
  }
}

TEST_CASE("a clock read by a combinational process takes the generic step at every edge") {
  Simulator sim;
  ClockBench t(sim, 10000, 5000);
  sim.elaborate();
  t.gen.step(5);
  CHECK(sim.direct_edge_count() == 0);
  // The watcher ran at elaboration (clk = 0), then on every change: five
  // rises and the four falls between.
  CHECK(t.log.changes.size() == 1 + 9);
  CHECK(t.log.rises.size() == 5);
}

TEST_CASE("the schedule's statistics say how each running clock's edges run") {
  {
    Simulator sim;
    SwapBench t(sim); // RG1 and RG2 on the rising edge, nothing else on clk
    sim.elaborate();
    const auto& c = sim.schedule_stats().clocks;
    REQUIRE(c.size() == 1);
    CHECK(c[0].signal == "top.clk");
    CHECK(c[0].rise_readers == 2);
    CHECK(c[0].direct);
  }
  {
    Simulator sim;
    ClockBench t(sim, 10000, 5000); // EdgeLog's watcher reads clk's changes
    sim.elaborate();
    const auto& c = sim.schedule_stats().clocks;
    REQUIRE(c.size() == 1);
    CHECK(c[0].rise_readers == 1);
    CHECK_FALSE(c[0].direct);
  }
  {
    Simulator sim;
    sim.set_inline_clock_edges(false);
    SwapBench t(sim);
    sim.elaborate();
    REQUIRE(sim.schedule_stats().clocks.size() == 1);
    CHECK_FALSE(sim.schedule_stats().clocks[0].direct);
  }
  {
    Simulator sim;
    SwapBench t(sim);
    t.gen.stop(); // never runs: no edges to describe
    sim.elaborate();
    CHECK(sim.schedule_stats().clocks.empty());
  }
}

TEST_CASE("a clock read only by rising-edge processes commits every edge directly") {
  Simulator sim;
  SwapBench t(sim);
  sim.elaborate();
  t.gen.step(5);
  CHECK(sim.direct_edge_count() == 9); // five rises, four falls
  CHECK(sim.now() == 45000);
  CHECK(t.gen.cycles() == 5);
  CHECK(t.gen.next_rise() == 55000);
  CHECK(t.clk.read() == 1);
  sim.run_until(50000);
  CHECK(t.clk.read() == 0);
  CHECK(sim.direct_edge_count() == 10);
}

// ---- the clock ----------------------------------------------------------

TEST_CASE("step(n) runs exactly n rising edges at phase + k·period, falling half a period later") {
  Simulator sim;
  ClockBench t(sim, 8000, 3000);
  sim.elaborate();
  CHECK(t.gen.period() == 8000);
  CHECK(t.gen.next_rise() == 3000);
  t.gen.step(0);
  CHECK(t.gen.cycles() == 0);
  CHECK(sim.now() == 0);

  t.gen.step(3);
  CHECK(t.gen.cycles() == 3);
  CHECK(sim.now() == 3000 + 2 * 8000);
  CHECK(t.gen.next_rise() == 3000 + 3 * 8000);
  CHECK(t.log.rises == std::vector<std::uint64_t>{3000, 11000, 19000});
  using C = std::vector<std::pair<std::uint64_t, int>>;
  // (0, 0): the watcher's initialisation run.
  CHECK(t.log.changes == C{{0, 0}, {3000, 1}, {7000, 0}, {11000, 1}, {15000, 0}, {19000, 1}});

  t.gen.step(2);
  CHECK(t.gen.cycles() == 5);
  CHECK(t.log.rises == std::vector<std::uint64_t>{3000, 11000, 19000, 27000, 35000});
}

TEST_CASE("the default phase puts the first rising edge at half a period") {
  Simulator sim;
  ClockBench t(sim, 10000, -1);
  sim.elaborate();
  t.gen.step();
  CHECK(t.log.rises == std::vector<std::uint64_t>{5000});
  CHECK(sim.now() == 5000);
}

TEST_CASE("an odd period at phase 0 rises at 0 and falls after period/2 rounded down") {
  Simulator sim;
  ClockBench t(sim, 7, 0);
  sim.elaborate();
  t.gen.step(3);
  CHECK(t.log.rises == std::vector<std::uint64_t>{0, 7, 14});
  using C = std::vector<std::pair<std::uint64_t, int>>;
  CHECK(t.log.changes == C{{0, 0}, {0, 1}, {3, 0}, {7, 1}, {10, 0}, {14, 1}});
}

TEST_CASE("a clock rejects a period under 2 ps and a multi-bit signal") {
  Simulator sim;
  struct Top : Module {
    Signal clk{*this, "clk", Format::bit()};
    Signal bus{*this, "bus", Format::u(2, 0)};
    explicit Top(Simulator& s) : Module(s, "top") {}
  } t(sim);
  CHECK_THROWS_AS(Clock(t, t.clk, 1), std::invalid_argument);
  CHECK_THROWS_AS(Clock(t, t.bus, 10), std::invalid_argument);
}

TEST_CASE("run_until(pred, max) returns the clocks it took and throws past max") {
  Simulator sim;
  testing::CountingTop t(sim, 4);
  sim.elaborate();
  // Counting up from 0, q = 5 after the fifth edge.
  CHECK(t.gen.run_until([&] { return t.ct.q.read() == 5; }, 100) == 5);
  CHECK(t.gen.cycles() == 5);
  CHECK(t.gen.run_until([&] { return t.ct.q.read() == 5; }, 100) == 0);
  // q reaches 12 seven clocks later; allowing only 6 throws after running 6.
  CHECK_THROWS_AS(t.gen.run_until([&] { return t.ct.q.read() == 12; }, 6), std::runtime_error);
  CHECK(t.gen.cycles() == 11);
  CHECK(t.ct.q.read() == 11);
}

// ---- timed events -------------------------------------------------------

TEST_CASE("timed processes run once at elaboration in declaration order") {
  Simulator sim;
  Recorder r(sim);
  sim.elaborate();
  CHECK(r.log == std::vector<std::string>{"a@0", "b@0", "c@0"});
}

TEST_CASE("timed events due at the same time run in the order they were scheduled") {
  Simulator sim;
  Recorder r(sim);
  sim.elaborate();
  r.log.clear();
  sim.schedule(*r.c, 100);
  sim.schedule(*r.a, 100);
  sim.schedule(*r.b, 50);
  sim.schedule(*r.b, 100);
  sim.schedule(*r.a, 120);
  sim.schedule(*r.c, 120);
  sim.run_until(110);
  CHECK(r.log == std::vector<std::string>{"b@50", "c@100", "a@100", "b@100"});
  CHECK(sim.now() == 110);
  sim.run_until(200);
  CHECK(r.log == std::vector<std::string>{"b@50", "c@100", "a@100", "b@100", "a@120", "c@120"});
}

TEST_CASE("two timed processes scheduling each other alternate at the given delay") {
  Simulator sim;
  CHECK(ping(sim, 3, 10, 100, 1000) == std::vector<std::string>{"P@100", "Q@110", "P@120", "Q@130", "P@140", "Q@150"});
}

TEST_CASE("a timed process scheduled for the current time runs after its scheduler, at the same time") {
  Simulator sim;
  // Delay 0: every run schedules the peer at now.
  CHECK(ping(sim, 2, 0, 40, 40) == std::vector<std::string>{"P@40", "Q@40", "P@40", "Q@40"});
  CHECK(sim.now() == 40);
}

TEST_CASE("a module whose caller chooses its place is a top without a parent and a child with one") {
  Simulator sim, other;
  Module top(sim, nullptr, "top");
  Module child(sim, &top, "child");
  Module plain(top, "plain");
  CHECK(sim.tops() == std::vector<Module*>{&top});
  CHECK(top.children() == std::vector<Module*>{&child, &plain});
  CHECK(child.path() == "top.child");
  CHECK(top.path() == "top");
  // A parent of another simulator is refused, naming both.
  try {
    Module stray(other, &top, "stray");
    FAIL("a child in another simulator's module was accepted");
  } catch (const std::invalid_argument& e) {
    CHECK(std::string(e.what()) == "top: cannot hold stray: it belongs to another simulator");
  }
  CHECK(top.children().size() == 2);
}
