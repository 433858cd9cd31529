// A step session driven as a script would drive it, in-process: breakpoints
// that fire on entry into their condition, watchpoints, next over a
// micro-loop, going back, print formats, the output cap and Ctrl-C. Clock
// numbers are worked out from the microprograms (microcode/*.uc) and
// README's table of Fig. 3.3 at x = 0.3.
#include "host/cli/cli_support.hpp"
#include "host/cli/step/interrupt.hpp"
#include "host/cli/step/session.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <csignal>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace hwsim;
using namespace hwsim::host;

namespace {

struct Script {
  std::ostringstream out, err;
  step::Session session;

  explicit Script(const std::string& id, schematics::Values in = {}, bool terminal = false)
      : session([id] { return build(id, {}); }, example(id, std::move(in)), out, err, terminal) {}

  static schematics::Values example(const std::string& id, schematics::Values in) {
    auto inst = build(id, {});
    default_inputs(*inst.top, in);
    return in;
  }

  // Runs the commands; returns the lines they printed on standard output.
  std::vector<std::string> run(const std::string& commands) {
    out.str("");
    std::istringstream in(commands);
    for (std::string line; std::getline(in, line);) session.command(line);
    std::vector<std::string> lines;
    std::istringstream o(out.str());
    for (std::string l; std::getline(o, l);) lines.push_back(l);
    return lines;
  }
};

bool has(const std::vector<std::string>& lines, const std::string& line) {
  return std::find(lines.begin(), lines.end(), line) != lines.end();
}

std::size_t starting(const std::vector<std::string>& lines, const std::string& prefix) {
  return static_cast<std::size_t>(
      std::count_if(lines.begin(), lines.end(), [&](const std::string& l) { return l.rfind(prefix, 0) == 0; }));
}

// Checks each (i, text): line i of `lines` is `text`.
void check_lines(const std::vector<std::string>& lines,
                 std::initializer_list<std::pair<std::size_t, std::string>> expect) {
  for (const auto& [i, text] : expect) {
    CAPTURE(i);
    CHECK(lines.at(i) == text);
  }
}

} // namespace

TEST_CASE("a breakpoint in a micro-loop fires once, on entry, and the next run leaves the loop") {
  // Fig. 3.5's program: instruction 0, then `loop` (address 1) m − 1 times
  // (CT counts m − 2 down to its terminal count), then `done`: with the
  // example's m = 16, uPC is `loop` after clocks 1–15 and done after 17.
  Script s("fig3_5");
  auto l = s.run("break SEQ.uPC==loop\nrun\n");
  check_lines(l, {{0, "breakpoint 1: stops when SEQ.uPC==loop becomes true"}, {1, "breakpoint 1: SEQ.uPC==loop"}});
  CHECK(l[2].rfind("clock 1  uPC=1  5 ns  microcode/fig3_5.uc:7  loop: ", 0) == 0);
  // Level-sensitive, it would stop at clock 2; on entry only, it runs out.
  l = s.run("run\ninfo breaks\n");
  check_lines(l, {{0, "done after clock 17"},
                  {1, "clock 17  uPC=0 (done)  165 ns"},
                  {3, "1    breakpoint  y       1  SEQ.uPC==loop"}});
  // The next computation enters the loop again: one more hit, at clock 18.
  l = s.run("load m=16\nrun\n");
  CHECK(l[1] == "breakpoint 1: SEQ.uPC==loop");
  CHECK(l[2].rfind("clock 18  uPC=1", 0) == 0);
  // Disabled it does not stop; deleted it is gone.
  l = s.run("run\nload m=16\ndisable 1\nrun\nenable 1\ninfo breaks\ndelete 1\ninfo breaks\n");
  check_lines(l, {{0, "done after clock 34"},
                  {3, "done after clock 51"},
                  {6, "1    breakpoint  y       2  SEQ.uPC==loop"},
                  {7, "no breakpoints or watchpoints"}});
  CHECK(s.session.failures() == 0);
  // A number with no breakpoint is an error.
  s.run("delete 7\n");
  CHECK(s.err.str() == "<stdin>:15: error: no breakpoint 7 (info breaks lists them)\n");
  CHECK(s.session.failures() == 1);
}

TEST_CASE("a watchpoint stops at every change of its signal and shows the old and new values") {
  // Fig. 3.3 at x = 0.3: CT2 counts 1, 2, 3 over clocks 1–3 and clears at 4.
  Script s("fig3_3", {{"x", {0.3}}});
  auto l = s.run("watch CT2.q\nrun\nrun\nrun\nrun\n");
  CHECK(l[0] == "watchpoint 1: CT2.q");
  const std::vector<std::string> hits = {
      "watchpoint 1: CT2.q = 0 (0x0) → 1 (0x1)", "watchpoint 1: CT2.q = 1 (0x1) → 2 (0x2)",
      "watchpoint 1: CT2.q = 2 (0x2) → 3 (0x3)", "watchpoint 1: CT2.q = 3 (0x3) → 0 (0x0)"};
  std::vector<std::string> seen;
  for (const auto& line : l)
    if (line.rfind("watchpoint 1: CT2.q =", 0) == 0) seen.push_back(line);
  CHECK(seen == hits);
  // The fourth change came with `done`: the hit is reported, not "done after".
  CHECK(l.back() == "clock 4  uPC=0 (done)  35 ns");
  CHECK(starting(l, "done after") == 0);
}

TEST_CASE("next runs a micro-loop to its end; an empty line repeats step or next only at a terminal") {
  Script s("fig3_5");
  auto l = s.run("step\nnext\nnext\n");
  // Clock 1 enters `loop`; its m − 1 = 15 passes end after clock 16 at
  // address 2 (`FB.we done`), which the next `next` executes.
  CHECK(l[0].rfind("clock 1  uPC=1  5 ns  microcode/fig3_5.uc:7  loop: ", 0) == 0);
  CHECK(has(l, "clock 16  uPC=2  155 ns  microcode/fig3_5.uc:8  FB.we done"));
  CHECK(l.back() == "clock 17  uPC=0 (done)  165 ns");
  // In a script an empty line does nothing; at a terminal it repeats.
  Script piped("fig3_3");
  l = piped.run("step\n\n\n");
  CHECK(starting(l, "clock ") == 1);
  Script typed("fig3_3", {}, true);
  l = typed.run("set quiet on\nstep\n\n\n");
  CHECK(l == std::vector<std::string>{"clock 1  uPC=1  5 ns  microcode/fig3_3.uc:6  CT2.inc RG.en",
                                      "clock 2  uPC=2  15 ns  microcode/fig3_3.uc:7  CT2.inc PSm.en",
                                      "clock 3  uPC=3  25 ns  microcode/fig3_3.uc:8  CT2.clr PSm.en done"});
}

TEST_CASE("back, goto and restart show the words a plain session shows at that clock") {
  // README's table at x = 0.3: PSm.q after clock 2 = C = 1.57000732,
  // after clock 3 = C + A·x² = 1.557053 (printed to 9 digits here).
  Script plain("fig3_3", {{"x", {0.3}}});
  const auto at2 = plain.run("step 2\nprint/x PSm.q RG.q CT2.q SEQ.uPC\n");
  const auto at3 = plain.run("step\nprint/x PSm.q RG.q CT2.q SEQ.uPC\n");
  Script s("fig3_3", {{"x", {0.3}}});
  auto l = s.run("run\nback 2\nprint/x PSm.q RG.q CT2.q SEQ.uPC\n");
  CHECK(l[2].rfind("clock 2  uPC=2  15 ns", 0) == 0);
  CHECK(std::vector<std::string>(l.end() - 4, l.end()) == std::vector<std::string>(at2.end() - 4, at2.end()));
  CHECK(l[3] == "PSm.q = 0x00191ec");
  l = s.run("restart\ngoto 3\nprint/x PSm.q RG.q CT2.q SEQ.uPC\n");
  CHECK(l[0].rfind("clock 0  uPC=0  0 ns  microcode/fig3_3.uc:5", 0) == 0);
  CHECK(std::vector<std::string>(l.end() - 4, l.end()) == std::vector<std::string>(at3.end() - 4, at3.end()));
  // Back over a load and forward again: the load is made again at its
  // clock, and the second computation ends on the word a plain one does.
  const auto second = plain.run("run\nload x=-0.7\nrun\nprint/x PSm.q\n");
  l = s.run("goto 4\nload x=-0.7\nstep 2\nback 3\nrun\nrun\nprint/x PSm.q\n");
  CHECK(has(l, "inputs loaded again at clock 4, as before: x=-0.7"));
  CHECK(has(l, "done after clock 8"));
  CHECK(l.back() == second.back());
  CHECK(s.session.failures() == 0);
  s.run("back 100\n");
  CHECK(s.err.str() == "<stdin>:14: error: back 100: the session is at clock 8\n");
}

TEST_CASE("print shows a word as a decimal, in hex, in binary, as its raw integer, or all of them") {
  // MS.y after clock 1 = A = −9437 / 2^16: 0x1ffdb23 in its 25 bits (s9.16).
  Script s("fig3_3", {{"x", {0.3}}});
  const auto l = s.run("step\nprint MS.y\nprint/x MS.y\nprint/b MS.y\nprint/d MS.y\nprint/all MS.y\np/f CT2.q\n");
  const std::vector<std::string> want = {
      "MS.y = -0.143997192 (0x1ffdb23 s9.16)",
      "MS.y = 0x1ffdb23",
      "MS.y = 0b1111111111101101100100011",
      "MS.y = -9437",
      "MS.y = -0.143997192  raw -9437  0x1ffdb23  0b1111111111101101100100011  s9.16",
      "CT2.q = 1 (0x1)"};
  CHECK(std::vector<std::string>(l.end() - 6, l.end()) == want);
  s.run("print/z MS.y\nstep/x\n");
  CHECK(s.err.str() == "<stdin>:8: error: no format '/z' (/f decimal, /x hex, /b binary, /d raw integer, /all)\n"
                       "<stdin>:9: error: step takes no /format\n");
}

TEST_CASE("display shows signals in their format, or whether a condition holds, at every stop") {
  // x = −0.2 < 0: clock 1 branches to `neg` (address 4, line 9 of the
  // program); CT2 counts 0, 1, 2 over clocks 0–2.
  Script s("fig3_3", {{"x", {-0.2}}});
  auto l = s.run("display SEQ.uPC==neg\ndisplay/x CT2.q\nset quiet on\nstep\ninfo display\nundisplay 1\nstep\n");
  CHECK(l == std::vector<std::string>{"1: SEQ.uPC==neg = false", "2: CT2.q = 0x0",
                                      "clock 1  uPC=4  5 ns  microcode/fig3_3.uc:9  neg: CT2.inc RG.en",
                                      "1: SEQ.uPC==neg = true", "2: CT2.q = 0x1", "1: SEQ.uPC==neg", "2: /x CT2.q",
                                      "clock 2  uPC=5  15 ns  microcode/fig3_3.uc:10  CT2.inc PSm.en PSm.sub",
                                      "2: CT2.q = 0x2"});
}

TEST_CASE("a long command prints a summary, not a line per clock, and stops where it is told") {
  // Fig. 4.10 changes far more than 100 signals at its first clock.
  Script s("fig4_10");
  auto l = s.run("step\n");
  CHECK(l.size() == 102); // the stop line, 100 changes, the note
  CHECK(l.back().find("more lines not shown: set limit 0 shows all") != std::string::npos);
  l = s.run("set quiet on\nstep 300\n");
  // 100 stop lines of the first 299 clocks, the note, the last stop line.
  CHECK(l.size() == 102);
  l = s.run("restart\nrun\n");
  CHECK(l.size() == 3); // restart's stop line, "done after clock 166", the stop line
  CHECK(l[1] == "done after clock 166");
}

TEST_CASE("Ctrl-C interrupts a run after the clock it came in, and the session goes on from there") {
  Script s("fig3_3", {{"x", {0.3}}});
  {
    step::InterruptScope scope;
    std::raise(SIGINT); // handled: sets the flag, the process goes on
    CHECK(step::interrupted());
    const auto l = s.run("run\n");
    CHECK(l[0] == "interrupted after 1 clock");
    CHECK(l[1].rfind("clock 1  uPC=1", 0) == 0);
    CHECK_FALSE(step::interrupted()); // each command starts afresh
  }
  const auto l = s.run("run\nprint/x PSm.q\n");
  CHECK(l[0] == "done after clock 4");
  CHECK(l.back() == "PSm.q = 0x00143f5"); // the result of a run without a stop (README: 1.26545715)
}

TEST_CASE("going forward with a vcd open steps every clock into it, past the snapshots of a history gone back over") {
  // Fig. 4.10 idles once done: 1000 clocks lay down snapshots at 256, 512
  // and 768; back at clock 10 with the clock traced, `goto 900` dumps all
  // 890 rising edges after the first (none jumped over by a snapshot).
  const std::string vcd = std::string(HWSIM_TEST_OUT) + "/step_forward_traced.vcd";
  Script s("fig4_10");
  s.run("set quiet on\nstep 1000\ngoto 10\nvcd " + vcd + " clk");
  const auto lines = s.run("goto 900");
  CHECK(s.err.str().empty());
  CHECK(starting(lines, "clock 900 ") == 1);
  s.session.finish();
  std::ifstream in(vcd);
  std::size_t rises = 0;
  for (std::string l; std::getline(in, l);) rises += l == "1!";
  CHECK(rises == 1 + 890); // clock 10's level in $dumpvars, then each edge
}
