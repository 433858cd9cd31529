// The session's commands and how it steps, stops and goes back.
#include "host/cli/step/session.hpp"

#include "host/cli/block_check.hpp"
#include "host/cli/step/help.hpp"
#include "host/cli/step/interrupt.hpp"

#include <fmt/format.h>
#include <ostream>
#include <sstream>

namespace hwsim::host::step {

namespace {

constexpr std::uint64_t run_cap = 1000000; // clocks a run or next takes before it gives up

std::uint64_t count(const std::string& a, const char* what, std::uint64_t lo = 1) {
  std::size_t used = 0;
  std::uint64_t n = 0;
  try {
    if (!a.empty() && a[0] != '-') n = std::stoull(a, &used);
  } catch (...) {
    used = 0;
  }
  if (used == 0 || used != a.size() || n < lo || n > 100000000)
    throw std::invalid_argument(fmt::format("{} takes a whole number from {} to 100000000, not '{}'", what, lo, a));
  return n;
}

bool repeatable(const std::string& cmd) { return cmd == "step" || cmd == "next"; }

} // namespace

Session::Session(TimeMachine::Build build, schematics::Values first, std::ostream& out, std::ostream& err,
                 bool terminal)
    : tm_(std::move(build), std::move(first)), out_(out), err_(err), terminal_(terminal) {
  bind();
}

Session::~Session() = default;

bool Session::command(const std::string& raw) {
  ++line_no_;
  std::string line = raw;
  if (line.find_first_not_of(" \t") == std::string::npos) {
    if (!terminal_ || last_step_.empty()) return true;
    line = last_step_;
  }
  std::istringstream ss(line);
  std::string word;
  ss >> word;
  if (word[0] == '#') return true;
  std::string rest;
  std::getline(ss, rest);
  std::vector<std::string> args;
  std::istringstream as(rest);
  for (std::string a; as >> a;) args.push_back(a);
  // print/x: the command, then its format.
  const auto slash = word.find('/');
  const std::string name = word.substr(0, slash);
  const std::string suffix = slash == std::string::npos ? "" : word.substr(slash + 1);
  const CommandHelp* c = find_command(name);
  shown_ = hidden_ = 0;
  try {
    if (c == nullptr) throw std::invalid_argument(fmt::format("unknown command '{}' (try help)", word));
    if (c->name == "quit") return false;
    if (!suffix.empty() && c->name != "print" && c->name != "display")
      throw std::invalid_argument(fmt::format("{} takes no /format", c->name));
    if (repeatable(c->name)) last_step_ = line;
    dispatch(c->name, suffix, args, rest);
  } catch (const std::exception& e) {
    ++failures_;
    // (A message quotes at most a screenful of what the line said.)
    if (terminal_) err_ << "error: " << clip(e.what(), 1000) << "\n";
    else err_ << fmt::format("<stdin>:{}: error: {}\n", line_no_, clip(e.what(), 1000));
  }
  out_.flush();
  clear_interrupt();
  return true;
}

void Session::dispatch(const std::string& cmd, const std::string& suffix, const std::vector<std::string>& args,
                       const std::string& rest) {
  const auto none = [&] {
    if (!args.empty()) throw std::invalid_argument(fmt::format("{} takes no arguments", cmd));
  };
  const Radix radix = suffix.empty() ? Radix::f : radix_of(suffix);
  if (cmd == "help") {
    if (args.size() > 1) throw std::invalid_argument("help takes one command name");
    out_ << (args.empty() ? help_text() : help_text(args[0]));
  } else if (cmd == "step") {
    if (args.size() > 1) throw std::invalid_argument("step takes one clock count");
    step(args.empty() ? 1 : count(args[0], "step"));
  } else if (cmd == "next") {
    if (args.size() > 1) throw std::invalid_argument("next takes one count");
    next(args.empty() ? 1 : count(args[0], "next"));
  } else if (cmd == "run") {
    none();
    run();
  } else if (cmd == "print") {
    print(args, radix);
  } else if (cmd == "display") {
    add_display(args, rest, radix);
  } else if (cmd == "undisplay") {
    if (args.empty()) displays_.clear();
    for (int n : numbers(args))
      if (std::erase_if(displays_, [&](const Display& d) { return d.number == n; }) == 0)
        throw std::invalid_argument(fmt::format("no display {} (info display lists them)", n));
  } else if (cmd == "regs") {
    none();
    for (const Signal* r : top().registers()) out_ << show_sig(index_of(*r)) << "\n";
  } else if (cmd == "break") {
    const int n = breaks_.add(BreakKind::breakpoint,
                              Condition::parse(rest, [this](const std::string& s) { return resolve(s); }), sigs_);
    out_ << fmt::format("breakpoint {}: stops when {} becomes true\n", n, breaks_.list().back().cond.text());
  } else if (cmd == "watch") {
    watch(args);
  } else if (cmd == "delete") {
    if (args.empty()) breaks_.clear();
    for (int n : numbers(args)) breaks_.remove(n);
  } else if (cmd == "disable" || cmd == "enable") {
    if (args.empty()) throw std::invalid_argument(fmt::format("{} takes breakpoint numbers (info breaks)", cmd));
    for (int n : numbers(args)) breaks_.enable(n, cmd == "enable", sigs_);
  } else if (cmd == "info") {
    info(args);
  } else if (cmd == "list") {
    none();
    out_ << listing();
  } else if (cmd == "expect") {
    expect(rest);
  } else if (cmd == "back") {
    if (args.size() > 1) throw std::invalid_argument("back takes one clock count");
    const std::uint64_t n = args.empty() ? 1 : count(args[0], "back");
    if (n > tm_.clock())
      throw std::invalid_argument(fmt::format("back {}: the session is at clock {}", n, tm_.clock()));
    travel(tm_.clock() - n);
  } else if (cmd == "goto") {
    if (args.size() != 1) throw std::invalid_argument("expected goto CLOCK");
    travel(count(args[0], "goto", 0));
  } else if (cmd == "restart") {
    none();
    travel(0);
  } else if (cmd == "load") {
    load(args);
  } else if (cmd == "result") {
    none();
    if (computing()) out_ << "(still running: the outputs are not the result yet)\n";
    out_ << result_table(top(), tm_.inputs().in);
  } else if (cmd == "blocks") {
    none();
    blocks();
  } else if (cmd == "vcd") {
    if (args.empty()) throw std::invalid_argument("expected vcd FILE [GLOB...]");
    if (trace_) trace_->close();
    trace_.reset();
    VcdRequest r;
    r.path = args[0];
    r.globs.assign(args.begin() + 1, args.end()); // as --vcd-signals: RG*, PSm.*
    trace_ = std::make_unique<Trace>(top(), r, "vcd");
    out_ << "tracing to " << args[0] << " from clock " << tm_.clock() << "\n";
  } else if (cmd == "set") {
    set(args);
  }
}

void Session::finish() {
  if (trace_) trace_->close();
  trace_.reset();
}

std::string Session::prompt() {
  return fmt::format("({} clock {}, {}) ", top().info().id, tm_.clock(), time_text(top().sim().now()));
}

// ---- stepping ----

// A computation is under way: started (start raised) and not yet done.
bool Session::computing() { return top().sequencer() != nullptr && (!top().finished() || top().start().bit()); }

std::vector<const Breakpoint*> Session::clock_once() {
  for (std::size_t i = 0; i < sigs_.size(); ++i) before_[i] = sigs_[i]->read();
  for (const HostLoad* l : tm_.step())
    out_ << fmt::format("inputs loaded again at clock {}, as before: {}\n", l->clock, inputs_text(l->in));
  return breaks_.check(sigs_, before_);
}

void Session::detail(const std::string& line) {
  if (limit_ != 0 && shown_ >= limit_) {
    ++hidden_;
    return;
  }
  ++shown_;
  out_ << line << "\n";
}

void Session::changes() {
  if (quiet_) return;
  for (std::size_t i = 0; i < sigs_.size(); ++i)
    if (i != clk_ && sigs_[i]->read() != before_[i]) detail("  " + show_sig(i));
}

void Session::report_hits(const std::vector<const Breakpoint*>& fired) {
  for (const Breakpoint* b : fired) {
    if (b->kind == BreakKind::breakpoint) {
      out_ << fmt::format("breakpoint {}: {}\n", b->number, b->cond.text());
      continue;
    }
    for (const NamedSignal& s : b->cond.signals())
      if (sigs_[s.index]->read() != before_[s.index]) {
        const Format& f = sigs_[s.index]->format();
        out_ << fmt::format("watchpoint {}: {} → {}\n", b->number, show(s.name, f, before_[s.index]),
                            show("", f, sigs_[s.index]->read()).substr(3));
      }
  }
}

void Session::left_out() {
  if (hidden_ > 0)
    out_ << fmt::format("({} more line{} not shown: set limit 0 shows all, set quiet on only the stop lines)\n",
                        hidden_, hidden_ == 1 ? "" : "s");
}

// What every stop ends with: lines left out, the hits, the stop line, the displays.
void Session::stopped(const std::vector<const Breakpoint*>& fired) {
  left_out();
  report_hits(fired);
  out_ << stop_line(top()) << "\n";
  show_displays();
}

// Each clock: its stop line and what changed; the last clock's stop line
// is shown whatever the limit. (Ctrl-C's flag is read once a clock: what
// ends the loop is what the output says.)
void Session::step(std::uint64_t n) {
  std::vector<const Breakpoint*> fired;
  bool cut = false;
  for (std::uint64_t k = 0; k < n; ++k) {
    fired = clock_once();
    cut = interrupted();
    if (k + 1 < n && fired.empty() && !cut) {
      detail(stop_line(top()));
      changes();
      continue;
    }
    if (cut && terminal_) out_ << "\n"; // after the terminal's ^C
    left_out();
    hidden_ = 0;
    out_ << stop_line(top()) << "\n";
    changes();
    break;
  }
  left_out();
  report_hits(fired);
  show_displays();
  if (cut) out_ << "interrupted\n";
}

void Session::next(std::uint64_t n) {
  microcode::Sequencer* seq = top().sequencer();
  std::vector<const Breakpoint*> fired;
  bool cut = false;
  for (std::uint64_t k = 0; k < n && fired.empty() && !cut; ++k) {
    if (seq == nullptr || (!seq->busy.bit() && !top().start().bit())) {
      fired = clock_once(); // combinational, or idle: a clock is an instruction
      cut = interrupted();
      continue;
    }
    const std::uint64_t pc = seq->addr.read();
    for (std::uint64_t i = 0; i < run_cap; ++i) {
      fired = clock_once();
      cut = interrupted();
      seq = top().sequencer();
      if (!fired.empty() || cut || top().finished() || seq->addr.read() > pc) break;
    }
  }
  if (cut && terminal_) out_ << "\n";
  stopped(fired);
  if (cut) out_ << "interrupted\n";
}

void Session::run() {
  if (top().sequencer() == nullptr) {
    out_ << "combinational: the outputs are settled\n";
    return;
  }
  if (!computing())
    throw std::invalid_argument(fmt::format(
        "the computation is done at clock {}: load new inputs, or go back (back, goto, restart)", tm_.clock()));
  const std::uint64_t from = tm_.clock();
  for (std::uint64_t i = 0; i < run_cap; ++i) {
    const auto fired = clock_once();
    if (!fired.empty()) return stopped(fired);
    if (top().finished()) {
      out_ << "done after clock " << tm_.clock() << "\n";
      return stopped({});
    }
    if (interrupted()) {
      const std::uint64_t ran = tm_.clock() - from;
      out_ << fmt::format("{}interrupted after {} clock{}\n", terminal_ ? "\n" : "", ran, ran == 1 ? "" : "s");
      return stopped({});
    }
  }
  out_ << fmt::format("no 'done' within {} clocks (run again to go on)\n", run_cap);
  stopped({});
}

void Session::travel(std::uint64_t clock) {
  if (clock < tm_.clock() && trace_) {
    trace_->close();
    out_ << fmt::format("vcd {} closed at clock {}: a dump cannot go back\n", trace_->path(), tm_.clock());
    trace_.reset();
  }
  tm_.go_to(clock, &interrupted, trace_ == nullptr);
  bind();
  breaks_.rebase(sigs_);
  const bool cut = interrupted() && tm_.clock() != clock;
  if (cut) out_ << fmt::format("{}interrupted at clock {}\n", terminal_ ? "\n" : "", tm_.clock());
  stopped({});
}

// New inputs (the others keep theirs) and start raised: the next clock
// begins the next computation, as a host would start it.
void Session::load(const std::vector<std::string>& args) {
  if (args.empty()) throw std::invalid_argument("load needs NAME=VALUE inputs (a vector as x,y,z)");
  schematics::Bench& s = top();
  if (computing())
    throw std::invalid_argument(fmt::format(
        "the computation started at clock {} is still running: run it to its end first", tm_.inputs().clock));
  schematics::Values next = tm_.inputs().in;
  for (auto& [name, v] : parse_inputs(args)) next[name] = v;
  default_inputs(s, next); // rejects a name the schematic has no input for
  try {
    s.load(next);
  } catch (const std::exception& e) {
    // The inputs before a bad value are written (queued) already: the
    // last inputs, valid, written again take their place.
    s.load(tm_.inputs().in);
    throw std::invalid_argument(e.what());
  }
  for (const auto& w : s.domain_warnings(next)) out_ << "warning: " << w << "\n";
  s.begin(next);
  tm_.loaded(std::move(next));
  breaks_.rebase(sigs_);
  out_ << "inputs loaded, start raised at clock " << tm_.clock() << "\n";
}

// The block check of a fresh run to this clock: what `run --blocks` counts,
// whichever way the session came here.
void Session::blocks() {
  schematics::Instance inst;
  std::unique_ptr<BlockCheck> check; // detaches before `inst` goes
  inst = tm_.replay_fresh(
      tm_.clock(), [&](schematics::Bench& s) { check = std::make_unique<BlockCheck>(s); }, [&] { check->finish(); });
  if (inst.top->sequencer() == nullptr) check->settled(); // its result is the settled state
  out_ << check->table();
}

} // namespace hwsim::host::step
