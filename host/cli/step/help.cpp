#include "host/cli/step/help.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <stdexcept>

namespace hwsim::host::step {

const std::vector<CommandHelp>& command_table() {
  static const std::vector<CommandHelp> table = {
      {"step",
       {"s"},
       "step [N]",
       "run N clocks (default 1), showing what changed at each",
       "Each clock prints its stop line (clock, micro-PC, the .uc line the next clock executes,\n"
       "the microinstruction, the simulated time) and every signal that changed, up to the\n"
       "line limit (set limit N); `set quiet on` prints the stop lines alone. A breakpoint\n"
       "that fires ends the steps. At a terminal, an empty line repeats the last step or next."},
      {"next",
       {"n"},
       "next [N]",
       "run to the next microinstruction down the listing, N times",
       "Runs until the micro-PC moves past the instruction it is at (so a micro-loop runs to\n"
       "its end, as gdb's next steps over a call), the computation is done or a breakpoint\n"
       "fires, and prints the stop line alone. On a combinational schematic: one clock."},
      {"run",
       {"continue", "c"},
       "run",
       "run until a breakpoint fires or the computation is done",
       "Prints no line per clock: the reason it stopped and the stop line. Stops after\n"
       "1000000 clocks without `done` (a runaway microprogram); Ctrl-C interrupts it."},
      {"print",
       {"p"},
       "print[/F] SIGNAL...",
       "a signal's value; /f decimal (default), /x, /b, /d raw, /all",
       "SIGNAL is named as in the VCD (PSm.q, SEQ.uPC); a block's label (PSm) gives each of\n"
       "its signals, a glob (RG*.q) every match. /f: decimal with the binary point and the word\n"
       "in hex; /x: the word in hex; /b: in binary; /d: the raw integer (signed if the format\n"
       "is); /all: every one of them."},
      {"display",
       {},
       "display[/F] SIGNAL... | CONDITION",
       "print these (or whether CONDITION holds) at every stop",
       "display PSm.q CT2.q prints both after every stop; display SEQ.uPC==loop && CT.q<3 prints\n"
       "true or false. info display lists them, undisplay N removes one."},
      {"undisplay", {}, "undisplay [N...]", "stop displaying N (all, without N)", ""},
      {"regs", {}, "regs", "every register", ""},
      {"break",
       {"b"},
       "break CONDITION",
       "stop when CONDITION becomes true",
       "CONDITION compares signals with == != < <= > >= against a decimal (1.57, rounded to the\n"
       "signal's format), raw bits (0x191ec, 0b101) or, for SEQ.uPC, a microcode label\n"
       "(SEQ.uPC==loop); `SIGNAL changed` holds on a clock that changed it; && || ! and\n"
       "parentheses combine them; a signal alone means != 0. It fires on the clock the\n"
       "condition becomes true, not while it stays true (a `changed` condition at every change).\n"
       "Examples: break SEQ.uPC==3   break PSm.q>1 && CT2.q!=0   break PSm.q changed"},
      {"watch",
       {},
       "watch SIGNAL...",
       "stop whenever SIGNAL changes, showing old and new values",
       "A watchpoint: a breakpoint on `SIGNAL changed` (a block's label or a glob: any of\n"
       "its signals). Listed, deleted, disabled and enabled with the breakpoints."},
      {"delete", {"d"}, "delete [N...]", "delete breakpoints or watchpoints N (all, without N)", ""},
      {"disable", {}, "disable N...", "keep breakpoints N but do not stop at them", ""},
      {"enable", {}, "enable N...", "stop at breakpoints N again", ""},
      {"info",
       {"i"},
       "info WHAT",
       "what the session holds: breaks, display, signals [GLOB], inputs, program",
       "info breaks: breakpoints and watchpoints, enabled or not, with their hit counts;\n"
       "info display: what every stop shows; info signals: every signal and its format;\n"
       "info inputs: the inputs loaded and when; info program: the microprogram, as list."},
      {"list", {"l"}, "list", "the microprogram, the instruction the next clock executes marked =>", ""},
      {"expect",
       {},
       "expect CONDITION",
       "check CONDITION now; if it does not hold, say why (exit status 1)",
       "For scripts: a failed expect prints the values it read to standard error and the\n"
       "session ends with exit status 1 (as does any command that failed)."},
      {"back",
       {},
       "back [N]",
       "go back N clocks (default 1)",
       "The state equals, bit for bit, a fresh session's at that clock with the same loads:\n"
       "the nearest snapshot before it is restored and replayed. Stepping on makes the same\n"
       "loads again at the same clocks, until a new load. An open vcd is closed first (a\n"
       "dump cannot go back)."},
      {"goto", {}, "goto CLOCK", "go to clock CLOCK, back or forward (no breakpoint stops it)", ""},
      {"restart", {}, "restart", "go back to clock 0, the first inputs loaded", ""},
      {"load", {}, "load NAME=VALUE...", "new inputs (the others kept) and start, once the computation is done", ""},
      {"result", {}, "result", "the outputs beside the float reference, as hwsim run prints them", ""},
      {"blocks", {}, "blocks", "each multiplier, adder, wired shift against exact arithmetic so far", ""},
      {"vcd", {}, "vcd FILE [GLOB...]", "dump a VCD from now on (closed at quit); the globs choose signals", ""},
      {"set",
       {},
       "set quiet on|off, set limit N",
       "quiet: stop lines only; limit: lines a command prints per clock",
       "set quiet on: step prints each clock's stop line and no changes.\n"
       "set limit N: a command prints at most N lines of changes (default 100; 0: no limit),\n"
       "then says how many it left out."},
      {"help", {"h"}, "help [COMMAND]", "this list, or more on one command", ""},
      {"quit", {"q", "exit"}, "quit", "end the session (an open vcd is closed); Ctrl-D too", ""},
  };
  return table;
}

const CommandHelp* find_command(const std::string& word) {
  for (const CommandHelp& c : command_table())
    if (c.name == word || std::find(c.aliases.begin(), c.aliases.end(), word) != c.aliases.end()) return &c;
  return nullptr;
}

std::string help_text() {
  std::string out;
  for (const CommandHelp& c : command_table()) {
    std::string shorts;
    for (const auto& a : c.aliases) shorts += (shorts.empty() ? " (" : ", ") + a;
    if (!shorts.empty()) shorts += ")";
    out += fmt::format("{:<34} {}\n", c.usage + shorts, c.summary);
  }
  out += "SIGNAL: as in the VCD (PSm.q, SEQ.uPC). help COMMAND says more. Ctrl-C interrupts a run.\n";
  return out;
}

std::string help_text(const std::string& command) {
  const CommandHelp* c = find_command(command);
  if (c == nullptr) throw std::invalid_argument(fmt::format("no command '{}' (help lists them)", command));
  std::string out = c->usage + "\n  " + c->summary + "\n";
  if (!c->aliases.empty()) {
    std::string a;
    for (const auto& s : c->aliases) a += (a.empty() ? "" : ", ") + s;
    out += "  also: " + a + "\n";
  }
  if (!c->details.empty()) {
    out += "\n";
    std::size_t i = 0;
    const std::string& d = c->details;
    while (i < d.size()) {
      const auto nl = d.find('\n', i);
      out += "  " + d.substr(i, nl == std::string::npos ? std::string::npos : nl - i) + "\n";
      if (nl == std::string::npos) break;
      i = nl + 1;
    }
  }
  return out;
}

} // namespace hwsim::host::step
