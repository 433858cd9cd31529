// The microprogram assembler against control words worked out by hand from
// the documented layout (Program::encode), every mistake it must report, and
// the sequencer's per-clock behaviour in a small netlist.
#include "blocks/primitives/counter.hpp"
#include "hwsim/core/clock.hpp"
#include "microcode/assembler.hpp"
#include "microcode/sequencer.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <vector>

using namespace hwsim;
using namespace hwsim::microcode;

namespace {

// Controls of the test programs: a 1-bit one, a 3-bit one and another 1-bit
// one, so the field positions are 0, 1–3 and 4.
std::vector<ControlField> test_fields() {
  return {{"A.en", 1, "enable A"}, {"M.sel", 3, "select of M"}, {"B.en", 1, "enable B"}};
}
// clang-format off
std::vector<StatusInput> test_status() { return {{"S0", "first status"}, {"T", "second status"}}; }

Program assemble_test(const std::string& text) { return assemble(text, "t.uc", test_fields(), test_status()); }

// The messages of the AssemblyError `text` raises (fails the test if none).
std::vector<std::string> errors_of(const std::string& text, const std::vector<ControlField>& fields = test_fields(),
                                   // clang-format on
                                   const std::vector<StatusInput>& status = test_status()) {
  try {
    assemble(text, "t.uc", fields, status);
  } catch (const AssemblyError& e) {
    // what() is the messages, one a line.
    std::string joined;
    for (const auto& m : e.messages) joined += (joined.empty() ? "" : "\n") + m;
    CHECK(std::string(e.what()) == joined);
    return e.messages;
  }
  FAIL("no AssemblyError for:\n" << text);
  return {};
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// The one message starting with `prefix` ("t.uc:3: "); fails unless exactly one.
std::string message_at(const std::vector<std::string>& msgs, const std::string& prefix) {
  std::vector<std::string> hits;
  for (const auto& m : msgs)
    if (m.rfind(prefix, 0) == 0) hits.push_back(m);
  CAPTURE(prefix);
  REQUIRE(hits.size() == 1);
  return hits[0];
}

} // namespace

TEST_CASE("the assembler turns labels, controls, branches and done into the control words of the documented layout") {
  const std::string text = "# a test program; comments with # and ;\n" // line 1
                           "start:  A.en M.sel=5          ; line 2, pc 0\n"
                           "        if S0 goto tail       # line 3, pc 1\n"
                           "\n"                                        // line 4
                           "        M.sel=0x7 B.en if !T goto start\n" // line 5, pc 2
                           "        goto start            ; line 6, pc 3\n"
                           "tail:   B.en done             ; line 7, pc 4\n";
  const Program p = assemble_test(text);
  REQUIRE(p.code.size() == 5);
  CHECK(p.file == "t.uc");
  CHECK(p.labels == std::map<std::string, int>{{"start", 0}, {"tail", 4}});

  // Layout, LSB first: A.en bit 0, M.sel bits 1–3, B.en bit 4; select field
  // for 2 + 2·2 = 6 codes → 3 bits (5–7); target for 5 addresses → 3 bits
  // (8–10); done bit 11. 12 bits in all.
  CHECK(p.select_bits() == 3);
  CHECK(p.target_bits() == 3);
  CHECK(p.word_bits() == 12);
  // pc 0: A.en = 1, M.sel = 5 → 1 + (5 << 1) = 0x00B; select 0 (next).
  CHECK(p.encode(0) == 0x00B);
  // pc 1: no controls; select 2 + 2·0 = 2 (S0 set) → 2 << 5 = 0x040; target 4 → 4 << 8 = 0x400.
  CHECK(p.encode(1) == 0x440);
  // pc 2: M.sel = 7 → 0x00E, B.en → 0x010; select 3 + 2·1 = 5 (T clear) → 5 << 5 = 0x0A0; target 0.
  CHECK(p.encode(2) == 0x0BE);
  // pc 3: select 1 (always) → 0x020; target 0.
  CHECK(p.encode(3) == 0x020);
  // pc 4: B.en → 0x010; done → 1 << 11 = 0x800.
  CHECK(p.encode(4) == 0x810);

  // The decoded instructions keep their source lines and branch kinds.
  CHECK(p.code[0].line == 2);
  CHECK(p.code[1].line == 3);
  CHECK(p.code[2].line == 5);
  CHECK(p.code[4].line == 7);
  CHECK(p.code[0].values == std::vector<std::uint64_t>{1, 5, 0});
  CHECK(p.code[2].values == std::vector<std::uint64_t>{0, 7, 1});
  CHECK(p.code[0].branch == Branch::next);
  CHECK(p.code[1].branch == Branch::if_set);
  CHECK(p.code[1].status == 0);
  CHECK(p.code[1].target == 4);
  CHECK(p.code[2].branch == Branch::if_clear);
  CHECK(p.code[2].status == 1);
  CHECK(p.code[2].target == 0);
  CHECK(p.code[3].branch == Branch::always);
  CHECK(p.code[3].target == 0);
  CHECK(p.code[4].done);
  CHECK_FALSE(p.code[3].done);
  CHECK(p.code[0].label == "start");
  CHECK(p.code[4].label == "tail");
  // The listing shows each address with its word in hex (3 digits for 12 bits).
  CHECK(contains(p.listing(), "440"));
  CHECK(contains(p.listing(), "810"));
}

TEST_CASE("the assembler reports every mistake of a program as file:line: message, all in one error") {
  const std::string text = "# every mistake, one a line\n" // 1
                           "start: A.en\n"                 // 2 (fine)
                           "Q.en\n"                        // 3 unknown control
                           "M.sel=8\n"                     // 4 too wide for 3 bits
                           "M.sel\n"                       // 5 multi-bit without a value
                           "M.sel=abc\n"                   // 6 not a number
                           "A.en A.en\n"                   // 7 given twice
                           "if Z goto start\n"             // 8 unknown status
                           "goto nowhere\n"                // 9 unknown label
                           "start: B.en\n"                 // 10 duplicate label
                           "9lives: B.en\n"                // 11 bad label
                           "goto start goto start\n"       // 12 two branches
                           "B.en done goto start\n"        // 13 done with a branch
                           "B.en done\n";                  // 14 (fine: the program ends)
  const auto msgs = errors_of(text);
  std::string all;
  for (const auto& m : msgs) all += m + "\n";
  INFO(all);
  CHECK(msgs.size() == 11);

  const std::string unknown = message_at(msgs, "t.uc:3: ");
  CHECK(contains(unknown, "Q.en"));
  for (const char* valid : {"A.en", "M.sel", "B.en"}) CHECK(contains(unknown, valid)); // lists the valid ones
  const std::string wide = message_at(msgs, "t.uc:4: ");
  CHECK(contains(wide, "8"));
  CHECK(contains(wide, "M.sel"));
  CHECK(contains(wide, "3-bit"));
  const std::string no_value = message_at(msgs, "t.uc:5: ");
  CHECK(contains(no_value, "M.sel"));
  CHECK(contains(no_value, "value"));
  const std::string nan = message_at(msgs, "t.uc:6: ");
  CHECK(contains(nan, "abc"));
  CHECK(contains(nan, "not a number"));
  CHECK(contains(message_at(msgs, "t.uc:7: "), "'A.en' given twice"));
  const std::string status = message_at(msgs, "t.uc:8: ");
  CHECK(contains(status, "unknown status 'Z'"));
  CHECK(contains(status, "S0"));
  CHECK(contains(status, "T"));
  CHECK(contains(message_at(msgs, "t.uc:9: "), "unknown label 'nowhere'"));
  CHECK(contains(message_at(msgs, "t.uc:10: "), "label 'start' defined twice"));
  CHECK(contains(message_at(msgs, "t.uc:11: "), "'9lives' is not a valid label"));
  CHECK(contains(message_at(msgs, "t.uc:12: "), "more than one branch"));
  CHECK(contains(message_at(msgs, "t.uc:13: "), "'done' and a branch"));
  // Lines 1, 2 and 14 are correct.
  for (const char* fine : {"t.uc:1: ", "t.uc:2: ", "t.uc:14: "})
    CHECK(std::none_of(msgs.begin(), msgs.end(), [&](const std::string& m) { return m.rfind(fine, 0) == 0; }));
}

TEST_CASE("a program without done, one that falls off its end, and an empty one are each an error at its line") {
  SUBCASE("no done at all: a loop") {
    const auto msgs = errors_of("top: A.en\n"
                                "     goto top\n");
    REQUIRE(msgs.size() == 1);
    CHECK(msgs[0].rfind("t.uc:2: ", 0) == 0); // reported at the last instruction
    CHECK(contains(msgs[0], "no 'done'"));
  }
  SUBCASE("the last instruction neither ends nor jumps") {
    const auto msgs = errors_of("A.en done\n"
                                "# a comment between\n"
                                "B.en\n");
    REQUIRE(msgs.size() == 1);
    CHECK(msgs[0].rfind("t.uc:3: ", 0) == 0);
    CHECK(contains(msgs[0], "fall off the end"));
  }
  SUBCASE("an empty text") {
    const auto msgs = errors_of("");
    REQUIRE(msgs.size() == 1);
    CHECK(msgs[0].rfind("t.uc:1: ", 0) == 0);
    CHECK(contains(msgs[0], "no instructions"));
  }
  SUBCASE("comments and blank lines only") {
    const auto msgs = errors_of("# nothing\n\n; here either\n");
    REQUIRE(msgs.size() == 1);
    CHECK(msgs[0].rfind("t.uc:", 0) == 0);
    CHECK(contains(msgs[0], "no instructions"));
  }
}

// ---- Sequencer ----------------------------------------------------------

namespace {

// A testbench-driven net: the test is its one driver.
struct Input : Signal {
  Input(Module& m, std::string name, Format f, std::uint64_t init = 0) : Signal(m, std::move(name), f, init) {
    set_external();
  }
};

std::vector<ControlField> seq_fields() { return {{"CT.en", 1, "count CT up"}, {"K", 2, "a 2-bit control"}}; }
// clang-format off
std::vector<StatusInput> seq_status() { return {{"S", "a status from the testbench"}}; }

// A sequencer whose `CT.en` control enables a 4-bit up-counter CT; `K` is
// left for the test to observe, and status S comes from the testbench.
struct SeqBench : Module {
  Signal clk{*this, "clk", Format::bit()};
  Clock gen{*this, clk}; // rising edges at 5000 + k·10000 ps
  Input start{*this, "start", Format::bit()};
  Input s{*this, "S", Format::bit()};
  Input zero{*this, "zero", Format::bit()};
  Input one{*this, "one", Format::bit(), 1};
  Input ld{*this, "ld", Format::u(4, 0)};
  Sequencer seq;
  blocks::Counter ct{*this, "CT", 4};
  SeqBench(Simulator& sim, const std::string& text)
      : Module(sim, "tb"), seq(*this, "SEQ", assemble(text, "seq.uc", seq_fields(), seq_status())) {
    seq.clk(clk);
    seq.start(start);
    seq.status("S")(s);
    ct.clk(clk);
    ct.ld(ld);
    ct.load(zero);
    ct.clr(zero);
    ct.up(one);
    ct.en(seq.control("CT.en"));
  }
  std::uint64_t k() { return seq.control("K").read(); }
  std::uint64_t ct_en() { return seq.control("CT.en").read(); }
  // The host's start handshake: raise it and let the decode settle (the
  // first instruction's controls show before any edge); lower it after the
  // first edge.
  void raise_start(Simulator& sim) {
    start.write(1);
    sim.settle();
  }
  void lower_start(Simulator& sim) {
    start.write(0);
    sim.settle();
  }
};
// clang-format on

struct Expect {
  int clock;
  std::uint64_t ct_en, k, upc, busy, done, ct;
};

void check_row(SeqBench& b, const Expect& e) {
  CAPTURE(e.clock);
  CHECK(b.ct_en() == e.ct_en);
  CHECK(b.k() == e.k);
  CHECK(b.seq.upc.read() == e.upc);
  CHECK(b.seq.busy.read() == e.busy);
  CHECK(b.seq.done.read() == e.done);
  CHECK(b.ct.q.read() == e.ct);
}

} // namespace

TEST_CASE("an idle sequencer drives every control low, whatever the clock does") {
  Simulator sim;
  SeqBench b(sim, "CT.en K=3 done\n");
  sim.elaborate();
  for (int c = 0; c <= 3; ++c) {
    if (c > 0) b.gen.step();
    check_row(b, {c, 0, 0, 0, 0, 0, 0});
  }
}

TEST_CASE("a sequencer shows instruction 0 before the first edge and steps one instruction per clock") {
  Simulator sim;
  SeqBench b(sim, "CT.en K=1\n"
                  "CT.en K=2\n"
                  "K=3 done\n");
  sim.elaborate();
  b.raise_start(sim);
  // Before any edge: instruction 0's controls, not yet busy.
  check_row(b, {0, 1, 1, 0, 0, 0, 0});
  CHECK(b.seq.addr.read() == 0);

  // Each row: the state once that clock's rising edge has settled. The
  // counter counts on the edges where CT.en was 1 before them (clocks 1, 2).
  const Expect table[] = {
      {1, 1, 2, 1, 1, 0, 1}, // instruction 1 on the controls
      {2, 0, 3, 2, 1, 0, 2}, // instruction 2 (done) on the controls
      {3, 0, 0, 0, 0, 1, 2}, // done: idle, controls low, uPC back to 0
      {4, 0, 0, 0, 0, 1, 2}, // stays idle and done
  };
  for (const Expect& e : table) {
    // Nothing moves until the edge.
    const std::uint64_t edge = b.gen.next_rise();
    const std::uint64_t upc_before = b.seq.upc.read(), ct_before = b.ct.q.read();
    sim.run_until(edge - 1);
    CHECK(b.seq.upc.read() == upc_before);
    CHECK(b.ct.q.read() == ct_before);
    b.gen.step();
    if (e.clock == 1) b.lower_start(sim);
    check_row(b, e);
  }
}

TEST_CASE("a k-instruction straight program takes exactly k clocks to done") {
  for (int k = 1; k <= 6; ++k) {
    CAPTURE(k);
    std::string text;
    for (int i = 1; i < k; ++i) text += "CT.en\n";
    text += "CT.en done\n";
    Simulator sim;
    SeqBench b(sim, text);
    sim.elaborate();
    b.raise_start(sim);
    int clocks = 0;
    while (!b.seq.done.bit() && clocks < 100) {
      b.gen.step();
      if (clocks == 0) b.lower_start(sim);
      ++clocks;
      // While running, uPC is the number of clocks so far.
      if (!b.seq.done.bit()) CHECK(b.seq.upc.read() == static_cast<std::uint64_t>(clocks));
    }
    CHECK(clocks == k);
    CHECK(b.ct.q.read() == static_cast<std::uint64_t>(k)); // CT.en in every instruction
    CHECK_FALSE(b.seq.busy.bit());
  }
}

TEST_CASE("a conditional branch is taken or not by the status input, for if S and if !S") {
  // pc 0 branches to `skip` (pc 3); not taken it runs pc 1 and pc 2.
  struct Case {
    const char* cond;
    int s;
    bool taken;
  };
  const Case cases[] = {{"S", 1, true}, {"S", 0, false}, {"!S", 0, true}, {"!S", 1, false}};
  for (const Case& c : cases) {
    CAPTURE(c.cond);
    CAPTURE(c.s);
    const std::string text = std::string("        CT.en if ") + c.cond +
                             " goto skip\n"
                             "        K=1\n"
                             "        K=2 done\n"
                             "skip:   K=3 done\n";
    Simulator sim;
    SeqBench b(sim, text);
    b.s.write(static_cast<std::uint64_t>(c.s));
    sim.elaborate();
    b.raise_start(sim);
    check_row(b, {0, 1, 0, 0, 0, 0, 0});
    b.gen.step();
    b.lower_start(sim);
    if (c.taken) {
      check_row(b, {1, 0, 3, 3, 1, 0, 1}); // at skip
      b.gen.step();
      check_row(b, {2, 0, 0, 0, 0, 1, 1}); // done after 2 clocks
    } else {
      check_row(b, {1, 0, 1, 1, 1, 0, 1});
      b.gen.step();
      check_row(b, {2, 0, 2, 2, 1, 0, 1});
      b.gen.step();
      check_row(b, {3, 0, 0, 0, 0, 1, 1}); // done after 3 clocks
    }
  }
}

TEST_CASE("a sequencer restarts from address 0 after done, and done stays up until the new run's first edge") {
  Simulator sim;
  SeqBench b(sim, "CT.en K=1\n"
                  "CT.en K=2 done\n");
  sim.elaborate();
  for (int run = 0; run < 2; ++run) {
    CAPTURE(run);
    const std::uint64_t ct0 = 2u * static_cast<unsigned>(run);
    const std::uint64_t done0 = run == 0 ? 0 : 1;
    b.raise_start(sim);
    check_row(b, {0, 1, 1, 0, 0, done0, ct0});
    b.gen.step();
    b.lower_start(sim);
    check_row(b, {1, 1, 2, 1, 1, 0, ct0 + 1});
    b.gen.step();
    check_row(b, {2, 0, 0, 0, 0, 1, ct0 + 2});
    b.gen.step(); // idle clock between the runs
    check_row(b, {3, 0, 0, 0, 0, 1, ct0 + 2});
  }
}
