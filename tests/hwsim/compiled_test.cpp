// The compiled schedule (Scheduling::compiled): the netlist written as C++
// (its cells' calls of their ops) and built by the system's compiler must reach the
// levelised schedule's words at every clock — the levelised schedule being
// the one the rest of the suite checks against exact values and the delta
// reference. Every comparison here runs two instances in lockstep on the
// same stimulus and compares every signal's word after every clock; and
// where the compiled schedule does not apply, it must say why.
#include "blocks/benches/catalogue.hpp"
#include "blocks/primitives/accumulating_adder.hpp"
#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/comparator.hpp"
#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/counter.hpp"
#include "blocks/primitives/interval_comparator.hpp"
#include "blocks/primitives/key_block.hpp"
#include "blocks/primitives/multi_operand_adder.hpp"
#include "blocks/primitives/multiplexer.hpp"
#include "blocks/primitives/multiplier.hpp"
#include "blocks/primitives/prom.hpp"
#include "blocks/primitives/register.hpp"
#include "blocks/primitives/sink.hpp"
#include "blocks/primitives/wired_shift.hpp"
#include "host/cli/cli_support.hpp"
#include "host/cli/trace.hpp"
#include "hwsim/core/clock.hpp"
#include "hwsim/trace/vcd.hpp"
#include "tests/support/traced_example.hpp"

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

using namespace hwsim;
using namespace hwsim::blocks;
namespace fs = std::filesystem;

namespace {

struct Input : Signal {
  Input(Module& m, std::string name, Format f) : Signal(m, std::move(name), f) { set_external(); }
};

// The words of every signal, in registration order.
std::vector<std::uint64_t> words(const Simulator& sim) {
  std::vector<std::uint64_t> w;
  for (const Signal* s : sim.signals()) w.push_back(*s->word());
  return w;
}

// The first signal whose words differ, for the failure message.
std::string first_difference(const Simulator& a, const Simulator& b) {
  for (std::size_t i = 0; i < a.signals().size(); ++i)
    if (*a.signals()[i]->word() != *b.signals()[i]->word())
      return fmt::format("{}: levelised {:#x}, compiled {:#x}", a.signals()[i]->path(), *a.signals()[i]->word(),
                         *b.signals()[i]->word());
  return "";
}

// Every block with a compiled form, in the formats and modes whose corners
// take different paths through its op: rounding to even, half up and truncation;
// saturation and wrap; signed and unsigned; sub and carry-in; a PROM read
// past its end both ways; a multiplexer's select past its channels; counting
// both ways through the wrap; an accumulator loading, holding, adding and
// subtracting; a pipelined product; a sink. Every input is the host's, so a
// falling edge runs the compiled inputs' function and a rising edge the
// edge's.
struct Zoo : Module {
  Signal clk{*this, "clk", Format::bit()};
  Clock gen{*this, clk};
  Input a{*this, "a", Format::s(12, 8)}, b{*this, "b", Format::s(10, 6)}, u{*this, "u", Format::u(9, 4)};
  Input bit0{*this, "bit0", Format::bit()}, bit1{*this, "bit1", Format::bit()}, bit2{*this, "bit2", Format::bit()};
  Input wa{*this, "wa", Format::s(40, 30)}, wb{*this, "wb", Format::s(30, 20)}, wu{*this, "wu", Format::u(30, 20)};
  Input sel{*this, "sel", Format::u(2, 0)}, addr{*this, "addr", Format::u(3, 0)}, ld{*this, "ld", Format::u(5, 0)};
  Multiplier even{
      *this, "MULe", Format::s(12, 8), Format::s(10, 6), Format::s(9, 5), Quant::round_half_even, Overflow::saturate};
  Multiplier up{*this,         "MULu", Format::s(12, 8), Format::s(10, 6), Format::s(9, 5), Quant::round_half_up,
                Overflow::wrap};
  Multiplier trunc{*this,           "MULt",          Format::s(12, 8),  Format::u(9, 4),
                   Format::u(8, 2), Quant::truncate, Overflow::saturate};
  Multiplier piped{
      *this, "MULp", Format::s(12, 8), Format::s(10, 6), Format::s(9, 5), Quant::round_half_even, Overflow::saturate,
      2};
  // Products of 70 bits: the 128-bit path.
  Multiplier wide{*this,
                  "MULw",
                  Format::s(40, 30),
                  Format::s(30, 20),
                  Format::s(32, 12),
                  Quant::round_half_even,
                  Overflow::saturate};
  Multiplier widest{
      *this, "MULv", Format::s(40, 30), Format::u(30, 20), Format::u(64, 30), Quant::round_half_up, Overflow::wrap};
  WiredShift ws_down{*this, "WSd", Format::s(12, 8), -3, Format::s(7, 2)};
  WiredShift ws_up{*this, "WSu", Format::s(12, 8), 2};
  Adder sat{*this, "SmS", Format::s(12, 8), Format::s(12, 8), Format::s(12, 8), Overflow::saturate};
  Adder wrap{*this, "SmW", Format::s(12, 8), Format::s(12, 8), Format::s(13, 8), Overflow::wrap};
  MultiOperandAdder sum3{*this, "Sm3", Format::s(12, 8), 3, Format::s(12, 8), Overflow::saturate};
  Comparator cmp{*this, "CMP", Format::s(12, 8)};
  IntervalComparator icmp{*this, "ICMP", Format::s(12, 8), {32, 100, 256, 1000}};
  Multiplexer mux{*this, "MX", Format::s(12, 8), 3};
  Prom rom0{*this, "PROMz", Format::u(3, 0), Format::u(6, 0), {5, 9, 33, 63, 1}, PastEnd::zero};
  Prom rom1{*this, "PROMl", Format::u(3, 0), Format::u(6, 0), {5, 9, 33, 63, 1}, PastEnd::last_word};
  KeyBlock key{*this, "BK", Format::s(12, 8)};
  Counter ct{*this, "CT", 5};
  AccumulatingAdder acc{*this, "PSm", Format::s(12, 8), Format::s(12, 8), Format::s(12, 8), Overflow::saturate};
  AccumulatingAdder accw{*this, "PSw", Format::u(6, 0), Format::u(5, 0), Format::u(5, 0), Overflow::wrap};
  Register rg{*this, "RG", Format::s(12, 8)};
  Sink sink{*this, "SNK", Format::s(12, 8)};
  explicit Zoo(Simulator& s) : Module(s, "zoo") {
    for (Multiplier* m : {&even, &up, &piped}) m->a(a), m->b(b), m->clk(clk);
    trunc.a(a), trunc.b(u), trunc.clk(clk);
    wide.a(wa), wide.b(wb), wide.clk(clk), widest.a(wa), widest.b(wu), widest.clk(clk);
    ws_down.x(a), ws_up.x(a);
    sat.a(a), sat.b(rg.q), sat.sub(bit0), sat.cin(bit1);
    wrap.a(a), wrap.b(acc.q), wrap.sub(bit1), wrap.cin(bit0);
    sum3.in(0)(a), sum3.in(1)(rg.q), sum3.in(2)(acc.q);
    cmp.a(a), cmp.b(rg.q);
    icmp.x(a);
    mux.sel(sel), mux.in(0)(a), mux.in(1)(rg.q), mux.in(2)(sat.sum);
    rom0.addr(addr), rom1.addr(addr);
    key.d(mux.y), key.open(bit2);
    ct.clk(clk), ct.ld(ld), ct.load(bit0), ct.clr(cmp.eq), ct.en(bit1), ct.up(bit2);
    acc.clk(clk), acc.d(a), acc.ld(key.y), acc.load(bit0), acc.clr(cmp.eq), acc.en(bit1), acc.sub(bit2);
    accw.clk(clk), accw.d(ld), accw.ld(ld), accw.load(cmp.gt), accw.clr(cmp.eq), accw.en(bit2), accw.sub(bit0);
    rg.clk(clk), rg.d(sum3.sum), rg.en(bit1), rg.clr(ct.tc);
    sink.clk(clk), sink.d(key.y), sink.valid(bit0);
  }
  void put(std::mt19937_64& rng) {
    for (Signal* s : {static_cast<Signal*>(&a), static_cast<Signal*>(&b), static_cast<Signal*>(&u),
                      static_cast<Signal*>(&wa), static_cast<Signal*>(&wb), static_cast<Signal*>(&wu),
                      static_cast<Signal*>(&bit0), static_cast<Signal*>(&bit1), static_cast<Signal*>(&bit2),
                      static_cast<Signal*>(&sel), static_cast<Signal*>(&addr), static_cast<Signal*>(&ld)}) {
      // Uniform words; an extreme one in eight clocks each (zero, all ones,
      // the most negative), where saturation and wrap differ; and one in
      // four with the low half of its bits clear, whose products end in
      // zeros often enough to tie where rounding drops bits.
      const std::uint64_t m = s->format().mask(), k = rng() % 8;
      const std::uint64_t low_half = (std::uint64_t{1} << (s->format().width / 2)) - 1;
      s->write(k == 0 ? 0 : k == 1 ? m : k == 2 ? (m >> 1) + 1 : k <= 4 ? rng() & m & ~low_half : rng() & m);
    }
  }
};

} // namespace

TEST_CASE("every block's compiled form gives the levelised schedule's words at every clock, corners included") {
  Simulator lev(1000, Scheduling::levelised), com(1000, Scheduling::compiled);
  Zoo zl(lev), zc(com);
  lev.elaborate();
  com.elaborate();
  const ScheduleStats& st = com.schedule_stats();
  REQUIRE_MESSAGE(st.compiled_off.empty(), st.compiled_off);
  // The edge: 8 clocked processes (MULp, CT, PSm, PSw, RG, SNK, … ) then what
  // they reach; the inputs reach every combinational process but the two
  // that read only clocked outputs (none here: each reads a host input too).
  CHECK(st.compiled_edge > 8);
  CHECK(st.compiled_inputs == st.static_processes);
  std::mt19937_64 rl(7), rc(7);
  for (int k = 0; k < 4000; ++k) {
    zl.put(rl);
    zc.put(rc);
    zl.gen.step();
    zc.gen.step();
    INFO("clock ", k);
    REQUIRE_MESSAGE(words(lev) == words(com), first_difference(lev, com));
  }
  CHECK(zl.sink.words() == zc.sink.words());
  CHECK(zc.sink.words().size() > 1000); // about half the clocks store
  // The compiled run took the compiled path: one delta an edge, against the
  // levelised schedule's several.
  CHECK(com.delta_count() < lev.delta_count());
}

TEST_CASE("every catalogue schematic compiles, and gives the levelised words after every clock of a sweep") {
  for (const auto& e : schematics::catalogue()) {
    const std::string id = e.info.id;
    CAPTURE(id);
    schematics::Params pl, pc;
    pl.scheduling = Scheduling::levelised;
    pc.scheduling = Scheduling::compiled;
    auto il = schematics::instantiate(id, pl), ic = schematics::instantiate(id, pc);
    const ScheduleStats& st = ic.sim->schedule_stats();
    REQUIRE_MESSAGE(st.compiled_off.empty(), st.compiled_off);
    CHECK(st.compiled_edge + st.compiled_inputs > 0);
    CHECK(fs::exists(st.compiled_library));
    const auto inputs = il.top->sweep_inputs(12, 99, {});
    REQUIRE(!inputs.empty());
    for (const auto& in : inputs) {
      // As Bench::run, a clock at a time.
      il.top->begin(in);
      ic.top->begin(in);
      if (il.top->sequencer() == nullptr) {
        // Combinational: the inputs settle, then one clock for the registers.
        for (auto* t : {il.top.get(), ic.top.get()}) {
          t->start().write(0);
          t->sim().settle();
          t->clock().step();
        }
        REQUIRE_MESSAGE(words(*il.sim) == words(*ic.sim), first_difference(*il.sim, *ic.sim));
      } else {
        std::uint64_t clocks = 0;
        do {
          REQUIRE(clocks < 100000);
          il.top->step_clock();
          ic.top->step_clock();
          ++clocks;
          REQUIRE_MESSAGE(words(*il.sim) == words(*ic.sim), first_difference(*il.sim, *ic.sim));
        } while (!il.top->finished());
        CHECK(ic.top->finished());
      }
      CHECK(il.top->outputs() == ic.top->outputs());
    }
  }
}

TEST_CASE("every catalogue schematic traced under the compiled schedule writes the levelised schedule's VCD") {
  // Its edges list every traced signal for the VCD writer, which compares
  // each with its old value: the same text as the levelised schedule's list
  // of committed changes.
  const fs::path dir = fs::path(HWSIM_TEST_OUT) / "compiled";
  fs::create_directories(dir);
  for (const auto& e : schematics::catalogue()) {
    const std::string id = e.info.id;
    CAPTURE(id);
    std::string vcd[2];
    std::uint64_t deltas[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
      auto [inst, in] = testing::example_under(id, k == 0 ? Scheduling::levelised : Scheduling::compiled);
      REQUIRE(inst.sim->schedule_stats().compiled_off.empty());
      auto& s = *inst.top;
      vcd[k] = testing::traced_vcd(s, dir / (id + (k == 0 ? ".levelised.vcd" : ".compiled.vcd")), [&] {
        const std::uint64_t d0 = inst.sim->delta_count();
        s.run(in);
        s.clock().step(3);
        deltas[k] = inst.sim->delta_count() - d0;
      });
    }
    CHECK(vcd[0].size() > 200);
    CHECK(vcd[0] == vcd[1]);
    // The compiled run's edges took the compiled path: one delta each.
    CHECK(deltas[1] < deltas[0]);
  }
}

TEST_CASE("a compiled run traced from the middle on writes the levelised run's VCD") {
  // Tracing takes the levelised path on the same words: the compiled edges
  // before must leave nothing pending that the traced ones would miss.
  const fs::path dir = fs::path(HWSIM_TEST_OUT) / "compiled";
  fs::create_directories(dir);
  std::string text[2];
  for (int k = 0; k < 2; ++k) {
    Simulator sim(1000, k == 0 ? Scheduling::levelised : Scheduling::compiled);
    Zoo z(sim);
    sim.elaborate();
    REQUIRE(sim.schedule_stats().compiled_off.empty());
    std::mt19937_64 rng(11);
    for (int c = 0; c < 300; ++c) {
      z.put(rng);
      z.gen.step();
    }
    const fs::path p = dir / (k == 0 ? "levelised.vcd" : "compiled.vcd");
    {
      VcdWriter vcd(sim, p.string());
      for (int c = 0; c < 200; ++c) {
        z.put(rng);
        z.gen.step();
      }
      vcd.close();
    }
    std::ifstream f(p, std::ios::binary);
    text[k].assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  }
  CHECK(text[0].size() > 5000);
  CHECK(text[0] == text[1]);
}

TEST_CASE("the host's writes to a compiled netlist's inputs behave as two-phase writes, whatever comes next") {
  // A compiled netlist's inputs skip the update list (Signal's hosted path):
  // a write waits in the signal until a falling edge commits every input at
  // once, or the generic step queues it. Against the levelised schedule, in
  // lockstep, over random operations: writes read back as the old word;
  // written twice, the last counts, and writing the word back undoes the
  // first; settle(); steps of 1 to 3 clocks; runs that stop between a falling
  // and a rising edge, so that the next writes wait before a rising edge;
  // and a tracer attached in the middle, just after writes.
  const fs::path dir = fs::path(HWSIM_TEST_OUT) / "compiled";
  fs::create_directories(dir);
  Simulator lev(1000, Scheduling::levelised), com(1000, Scheduling::compiled);
  Zoo zl(lev), zc(com);
  lev.elaborate();
  com.elaborate();
  REQUIRE(com.schedule_stats().compiled_off.empty());
  Zoo* const zoo[2] = {&zl, &zc};
  Simulator* const sim[2] = {&lev, &com};
  std::mt19937_64 rng(23), put_rng[2] = {std::mt19937_64(5), std::mt19937_64(5)};
  std::unique_ptr<VcdWriter> vcd[2];
  const fs::path vcd_path[2] = {dir / "hosted-levelised.vcd", dir / "hosted-compiled.vcd"};
  int between = 0, reads = 0;
  for (int op = 0; op < 3000; ++op) {
    const unsigned what = rng() % 6, n = 1 + rng() % 3;
    const std::uint64_t word = rng();
    for (int k = 0; k < 2; ++k) {
      Zoo& z = *zoo[k];
      Simulator& s = *sim[k];
      switch (what) {
      case 0: { // every input written: each still reads its old word
        const std::uint64_t a = z.a.read(), addr = z.addr.read();
        z.put(put_rng[k]);
        CHECK(z.a.read() == a);
        CHECK(z.addr.read() == addr);
        ++reads;
        break;
      }
      case 1: // written, then its word written back: as if never written
        z.sel.write(z.sel.read() ^ 1);
        z.sel.write(z.sel.read());
        z.wa.write(word);
        z.wa.write(word >> 3);
        break;
      case 2: s.settle(); break;
      case 3: z.gen.step(n); break;
      case 4: // to the middle of the clock: after its falling edge
        if (z.gen.signal().read() == 1) s.run_until(z.gen.next_rise() - z.gen.period() / 4), ++between;
        break;
      default: z.gen.step(); break;
      }
    }
    if (op == 1500) // a tracer from here on, writes just made
      for (int k = 0; k < 2; ++k) {
        zoo[k]->put(put_rng[k]);
        vcd[k] = std::make_unique<VcdWriter>(*sim[k], vcd_path[k].string());
      }
    INFO("operation ", op, " (", what, ")");
    REQUIRE_MESSAGE(words(lev) == words(com), first_difference(lev, com));
  }
  std::string text[2];
  for (int k = 0; k < 2; ++k) {
    vcd[k]->close();
    std::ifstream f(vcd_path[k], std::ios::binary);
    text[k].assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  }
  CHECK(text[0].size() > 5000);
  CHECK(text[0] == text[1]);
  CHECK(between > 100);
  CHECK(reads > 100);
  // The compiled run took its own path for most edges: fewer deltas.
  CHECK(com.delta_count() < lev.delta_count());
}

TEST_CASE("one clock stepped inline under the compiled schedule is one clock of run_until, counts included") {
  // Clock::step() runs a compiled netlist's usual clock inline, without
  // run_until. Against a twin driven through run_until to each rising edge,
  // and the levelised schedule, with new inputs every clock: the same words;
  // and, as the compiled cycle's contract has it, time at each rising edge
  // (first at half a period, then one period apart) and two deltas and two
  // direct edges a clock.
  Simulator inl(1000, Scheduling::compiled), via(1000, Scheduling::compiled), lev(1000, Scheduling::levelised);
  Zoo zi(inl), zv(via), zl(lev);
  for (Simulator* s : {&inl, &via, &lev}) s->elaborate();
  REQUIRE(inl.schedule_stats().compiled_off.empty());
  std::mt19937_64 ri(3), rv(3), rl(3);
  zi.put(ri), zv.put(rv), zl.put(rl);
  zi.gen.step(), via.run_until(zv.gen.next_rise()), zl.gen.step(); // from low: not the inline case
  const std::uint64_t d0 = inl.delta_count(), e0 = inl.direct_edge_count();
  CHECK(inl.now() == 5000);
  for (std::uint64_t k = 1; k <= 500; ++k) {
    zi.put(ri), zv.put(rv), zl.put(rl);
    zi.gen.step();
    via.run_until(zv.gen.next_rise());
    zl.gen.step();
    INFO("clock ", k);
    REQUIRE_MESSAGE(words(inl) == words(via), first_difference(inl, via));
    REQUIRE_MESSAGE(words(inl) == words(lev), first_difference(inl, lev));
    REQUIRE(inl.now() == 5000 + k * 10000);
    REQUIRE(via.now() == inl.now());
    REQUIRE(zi.gen.cycles() == 1 + k);
    REQUIRE(zi.gen.next_rise() == zv.gen.next_rise());
    REQUIRE(inl.delta_count() - d0 == 2 * k);
    REQUIRE(inl.direct_edge_count() - e0 == 2 * k);
    REQUIRE(via.delta_count() == inl.delta_count());
    REQUIRE(via.direct_edge_count() == inl.direct_edge_count());
  }
}

namespace {
// A clocked process of the test's own, with no compiled form.
struct Plain : Module {
  In clk{*this, "clk", Format::bit()};
  Signal q{*this, "q", Format::u(4, 0)};
  explicit Plain(Module& p) : Module(p, "PLAIN") {
    process<&Plain::tick>(this, "tick", ProcessKind::clocked).on_rise(clk).reads(q).drives(q);
  }
  void tick() { q.write(q.read() + 1); }
};
struct WithPlain : Module {
  Signal clk{*this, "clk", Format::bit()};
  Clock gen{*this, clk};
  Plain plain{*this};
  explicit WithPlain(Simulator& s) : Module(s, "top") { plain.clk(clk); }
};
// Two key blocks in a ring: a combinational loop.
struct Ring : Module {
  Signal clk{*this, "clk", Format::bit()};
  Clock gen{*this, clk};
  Input open{*this, "open", Format::bit()};
  KeyBlock k1{*this, "K1", Format::u(4, 0)}, k2{*this, "K2", Format::u(4, 0)};
  explicit Ring(Simulator& s) : Module(s, "top") { k1.d(k2.y), k1.open(open), k2.d(k1.y), k2.open(open); }
};
struct NoClock : Module {
  Input x{*this, "x", Format::u(4, 0)};
  KeyBlock k{*this, "K", Format::u(4, 0)};
  Input open{*this, "open", Format::bit()};
  explicit NoClock(Simulator& s) : Module(s, "top") { k.d(x), k.open(open); }
};
} // namespace

// Why a netlist `Top` is not compiled under `scheduling` ("" if it is, or
// if nothing was to be compiled).
template <class Top> std::string reason(Scheduling scheduling = Scheduling::compiled, bool edge_commits = true) {
  Simulator sim(1000, scheduling);
  sim.set_edge_commits(edge_commits);
  Top t(sim);
  sim.elaborate();
  if (scheduling != Scheduling::compiled) CHECK(sim.schedule_stats().compiled_library.empty());
  return sim.schedule_stats().compiled_off;
}

TEST_CASE("a netlist the compiled schedule cannot take stays levelised and says why") {
  {
    Simulator sim(1000, Scheduling::compiled);
    WithPlain t(sim);
    sim.elaborate();
    CHECK(sim.schedule_stats().compiled_off == "top.PLAIN (process tick) has no compiled form");
    CHECK(sim.schedule_stats().compiled_library.empty());
    t.gen.step(3);
    CHECK(t.plain.q.read() == 3); // levelised: it still runs
  }
  CHECK(reason<Ring>() == "top.K1 (process eval) is on a combinational loop");
  CHECK(reason<NoClock>() == "no clock runs");
  CHECK(reason<Zoo>(Scheduling::compiled, false) == "clocked outputs do not commit at the edge (set_edge_commits)");
  // Under the other schedules nothing is compiled and nothing is said.
  CHECK(reason<Zoo>(Scheduling::levelised).empty());
  CHECK(reason<Zoo>(Scheduling::delta).empty());
}

namespace {
// Sets an environment variable for a scope.
struct Env {
  std::string name, old;
  bool had;
  Env(const char* n, const std::string& v) : name(n) {
    const char* o = std::getenv(n);
    had = o != nullptr;
    if (had) old = o;
    setenv(n, v.c_str(), 1);
  }
  ~Env() {
    if (had) setenv(name.c_str(), old.c_str(), 1);
    else unsetenv(name.c_str());
  }
};
} // namespace

TEST_CASE("a netlist is compiled once into the cache under its source's hash, and found there again") {
  const fs::path cache = fs::path(HWSIM_TEST_OUT) / "compiled" / "fresh-cache";
  fs::remove_all(cache);
  const Env env("HWSIM_CACHE_DIR", cache.string());
  // A PROM word no other test uses, so that this source is new to the process.
  struct Fresh : Module {
    Signal clk{*this, "clk", Format::bit()};
    Clock gen{*this, clk};
    Input addr{*this, "addr", Format::u(2, 0)};
    Prom rom{*this, "PROM", Format::u(2, 0), Format::u(8, 0), {1, 2, 3, 0xa7}, PastEnd::last_word};
    Register rg{*this, "RG", Format::u(8, 0)};
    Constant one{*this, "ONE", Format::bit(), 1}, zero{*this, "ZERO", Format::bit(), 0};
    explicit Fresh(Simulator& s) : Module(s, "fresh") {
      rom.addr(addr), rg.clk(clk), rg.d(rom.data), rg.en(one.y), rg.clr(zero.y);
    }
  };
  std::string library;
  for (int k = 0; k < 2; ++k) {
    Simulator sim(1000, Scheduling::compiled);
    Fresh f(sim);
    sim.elaborate();
    const ScheduleStats& st = sim.schedule_stats();
    REQUIRE(st.compiled_off.empty());
    CHECK(st.compiled_built == (k == 0)); // built once; the second finds it loaded
    CHECK(fs::path(st.compiled_library).parent_path() == cache);
    CHECK(fs::path(st.compiled_library).filename().string().rfind("netlist-", 0) == 0);
    if (k == 1) CHECK(st.compiled_library == library);
    library = st.compiled_library;
    // Written and settled before the edge, the register takes the PROM's
    // word at address 3 (past the last word it would read 0xa7 again).
    f.addr.write(3);
    sim.settle();
    f.gen.step();
    CHECK(f.rg.q.read() == 0xa7);
  }
  // Only the library is left: the source and the compiler's log are gone.
  std::size_t files = 0;
  for (const auto& d : fs::directory_iterator(cache)) {
    ++files;
    CHECK(d.path().extension() == ".so");
  }
  CHECK(files == 1);
}

TEST_CASE("a compiler that cannot be run is one error naming it, and leaves nothing in the cache") {
  const fs::path cache = fs::path(HWSIM_TEST_OUT) / "compiled" / "no-compiler-cache";
  fs::remove_all(cache);
  const Env env1("HWSIM_CACHE_DIR", cache.string());
  const Env env2("HWSIM_CXX", "/nonexistent/c++");
  Simulator sim(1000, Scheduling::compiled);
  Zoo z(sim);
  std::string what;
  try {
    sim.elaborate();
  } catch (const std::runtime_error& e) {
    what = e.what();
  }
  CHECK(what == "compiled schedule: the C++ compiler /nonexistent/c++ failed: could not be run");
  CHECK(fs::is_empty(cache));
}
