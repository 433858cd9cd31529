// `hwsim step`: an interactive session on standard input, one command a line,
// so it works at a terminal and in a pipe. A mistake gets a message and the
// session goes on.
#include "host/cli/block_check.hpp"
#include "host/cli/commands.hpp"
#include "host/cli/trace.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <iostream>
#include <sstream>

namespace hwsim::host {

namespace {

struct Break {
  const Signal* sig;
  std::uint64_t bits;
  std::string text;
};

class Session {
public:
  Session(schematics::Bench& s, schematics::Values in, std::ostream& out)
      : s_(s), in_(std::move(in)), out_(out), check_(s) {
    for (const Signal* sig : s.sim().signals())
      if (sig != &s.clk()) all_.push_back(sig);
  }

  // Returns false on quit.
  bool command(const std::string& line) {
    std::istringstream ss(line);
    std::string cmd;
    if (!(ss >> cmd) || cmd[0] == '#') return true;
    std::vector<std::string> args;
    for (std::string a; ss >> a;) args.push_back(a);
    try {
      if (cmd == "quit" || cmd == "exit") return false;
      if (cmd == "help") help();
      else if (cmd == "step") step(args.empty() ? 1 : count(args[0]));
      else if (cmd == "run") run();
      else if (cmd == "load") load(args);
      else if (cmd == "result") result();
      else if (cmd == "blocks") {
        if (s_.sequencer() == nullptr) check_.settled(); // its result is the settled state
        out_ << check_.table();
      }
      else if (cmd == "print") {
        if (args.empty()) throw std::invalid_argument("print needs a signal name");
        for (auto& a : args)
          for (const Signal* sig : lookup_all(a)) out_ << show(*sig) << "\n";
      } else if (cmd == "regs") {
        for (const Signal* r : s_.registers()) out_ << show(*r) << "\n";
      } else if (cmd == "watch") {
        if (args.empty()) throw std::invalid_argument("watch needs a signal name");
        for (auto& a : args)
          for (const Signal* sig : lookup_all(a))
            if (std::find(watches_.begin(), watches_.end(), sig) == watches_.end()) watches_.push_back(sig);
      } else if (cmd == "unwatch") {
        for (auto& a : args)
          for (const Signal* sig : lookup_all(a)) std::erase(watches_, sig);
      } else if (cmd == "break") {
        if (args.size() != 1) throw std::invalid_argument("expected break SIGNAL==VALUE");
        add_break(args[0]);
      } else if (cmd == "vcd") {
        if (args.empty()) throw std::invalid_argument("expected vcd FILE [GLOB...]");
        if (trace_) trace_->close();
        VcdRequest r;
        r.path = args[0];
        r.globs.assign(args.begin() + 1, args.end()); // as --vcd-signals: RG*, PSm.*
        trace_ = std::make_unique<Trace>(s_, r, "vcd");
        out_ << "tracing to " << args[0] << " from clock " << s_.clock().cycles() << "\n";
      } else {
        throw std::invalid_argument(fmt::format("unknown command '{}' (try help)", cmd));
      }
    } catch (const std::exception& e) {
      out_ << "error: " << e.what() << "\n";
    }
    return true;
  }

  void finish() {
    if (trace_) trace_->close();
  }

private:
  static std::uint64_t count(const std::string& a) {
    try {
      std::size_t used = 0;
      auto n = std::stoull(a, &used);
      if (used != a.size() || n == 0 || n > 100000000) throw std::invalid_argument("");
      return n;
    } catch (...) {
      throw std::invalid_argument(fmt::format("step takes a clock count from 1, not '{}'", a));
    }
  }

  // A signal by its name below the schematic (PSm.q) or its full path.
  const Signal* find(const std::string& name) const {
    const Signal* sig = s_.device().find_signal(name);
    return sig ? sig : s_.sim().find_signal(name);
  }

  const Signal& lookup(const std::string& name) const {
    const Signal* sig = find(name);
    if (!sig) throw std::invalid_argument(fmt::format("unknown signal '{}' (names as in the VCD, e.g. PSm.q)", name));
    return *sig;
  }

  // A signal's name, a block's (PSm: each of its signals, SEQ.CROM's too),
  // or a glob over the names (RG*.q, SEQ.*_en), in declaration order.
  std::vector<const Signal*> lookup_all(const std::string& name) const {
    if (const Signal* sig = find(name)) return {sig};
    // A glob matches as --vcd-signals does; a block's name, what lies below it.
    const bool glob = name.find_first_of("*?[") != std::string::npos;
    const std::vector<std::string> pattern{glob ? name : name + ".*"};
    std::vector<const Signal*> out;
    for (const Signal* sig : s_.sim().signals())
      if (glob_match_any(pattern, sig->path())) out.push_back(sig);
    if (out.empty())
      throw std::invalid_argument(glob ? fmt::format("no signal matches '{}'", name)
                                       : fmt::format("unknown signal '{}' (names as in the VCD, e.g. PSm.q; a "
                                                     "block's name or a glob such as RG* gives several)",
                                                     name));
    return out;
  }

  std::string rel(const Signal& sig) const { return sig.path().substr(s_.path().size() + 1); }

  std::string show(const Signal& sig) const {
    const Format& f = sig.format();
    const int hex_digits = (f.width + 3) / 4;
    if (f.frac == 0 && !f.is_signed)
      return fmt::format("{} = {} (0x{:0{}x})", rel(sig), sig.read(), sig.read(), hex_digits);
    return fmt::format("{} = {:.9g} (0x{:0{}x} {})", rel(sig), sig.to_double(), sig.read(), hex_digits, f.str());
  }

  void add_break(const std::string& expr) {
    const auto eq = expr.find("==");
    if (eq == std::string::npos) throw std::invalid_argument("expected break SIGNAL==VALUE");
    const Signal& sig = lookup(expr.substr(0, eq));
    const std::string v = expr.substr(eq + 2);
    std::uint64_t bits;
    try {
      if (v.rfind("0x", 0) == 0) {
        std::size_t used = 0;
        bits = std::stoull(v, &used, 16);
        if (used != v.size()) throw std::invalid_argument("");
      } else {
        std::size_t used = 0;
        const double d = std::stod(v, &used);
        if (used != v.size()) throw std::invalid_argument("");
        bits = from_double(d, sig.format()).bits;
      }
    } catch (const std::out_of_range& e) {
      throw std::invalid_argument(fmt::format("break value: {}", e.what()));
    } catch (...) {
      throw std::invalid_argument(fmt::format("break value '{}' is not a number or 0x hex", v));
    }
    breaks_.push_back({&sig, bits & sig.format().mask(), expr});
    out_ << "break when " << expr << "\n";
  }

  // One clock; prints the clock number, the micro-PC and what changed.
  // Returns true if a breakpoint fired.
  bool one() {
    std::vector<std::uint64_t> before;
    before.reserve(all_.size());
    for (const Signal* sig : all_) before.push_back(sig->read());
    s_.step_clock();
    std::string line = fmt::format("clock {}", s_.clock().cycles());
    if (auto* seq = s_.sequencer())
      line += fmt::format("  uPC={}{}", seq->upc.read(), seq->done.bit() ? " (done)" : "");
    out_ << line << "\n";
    for (std::size_t i = 0; i < all_.size(); ++i)
      if (all_[i]->read() != before[i]) out_ << "  " << show(*all_[i]) << "\n";
    for (const Signal* w : watches_) out_ << "  watch " << show(*w) << "\n";
    for (const Break& b : breaks_)
      if (b.sig->read() == b.bits) {
        out_ << "break: " << b.text << "\n";
        return true;
      }
    return false;
  }

  void step(std::uint64_t n) {
    for (std::uint64_t i = 0; i < n; ++i)
      if (one()) return;
  }

  void run() {
    if (s_.sequencer() == nullptr) {
      out_ << "combinational: the outputs are settled\n";
      return;
    }
    for (std::uint64_t i = 0; i < 1000000; ++i) {
      if (one()) return;
      if (s_.finished()) {
        out_ << "done after clock " << s_.clock().cycles() << "\n";
        return;
      }
    }
    out_ << "no 'done' within 1000000 clocks\n";
  }

  // New inputs (the others keep theirs) and start raised: the next clock
  // begins the next computation, as a host would start it.
  void load(const std::vector<std::string>& args) {
    if (args.empty()) throw std::invalid_argument("load needs NAME=VALUE inputs (a vector as x,y,z)");
    if (!s_.finished())
      throw std::invalid_argument(
          fmt::format("the computation started at clock {} is still running: run it to its end first", started_));
    schematics::Values next = in_;
    try {
      for (auto& [name, v] : parse_inputs(args)) next[name] = v;
      default_inputs(s_, next); // rejects a name the schematic has no input for
    } catch (const std::exception& e) {
      throw std::invalid_argument(e.what());
    }
    try {
      s_.load(next);
    } catch (const std::exception& e) {
      // The inputs before a bad value are written (queued) already: the
      // last inputs, valid, written again take their place.
      s_.load(in_);
      throw std::invalid_argument(e.what());
    }
    for (const auto& w : s_.domain_warnings(next)) out_ << "warning: " << w << "\n";
    check_.finish(); // the last computation ends; the block check counts the next afresh
    s_.begin(next);
    in_ = std::move(next);
    started_ = s_.clock().cycles();
    out_ << "inputs loaded, start raised at clock " << started_ << "\n";
  }

  // The outputs beside the float reference for the inputs loaded.
  void result() {
    if (!s_.finished()) out_ << "(still running: the outputs are not the result yet)\n";
    out_ << result_table(s_, in_);
  }

  void help() {
    out_ << "step [N]            run N clocks (default 1), showing what changed\n"
            "run                 run to the end of the computation\n"
            "print SIGNAL...     value in hex and decimal (names as in the VCD: PSm.q, SEQ.uPC;\n"
            "                    a block's name, PSm, for all of its signals; a glob, RG*.q)\n"
            "regs                every register\n"
            "watch SIGNAL...     show them after every clock (unwatch SIGNAL... to stop)\n"
            "break SIGNAL==VALUE stop stepping when SIGNAL equals VALUE (decimal or 0x bits)\n"
            "vcd FILE [GLOB...]  dump a VCD from now on (closed at quit); the globs choose signals\n"
            "result              the outputs beside the float reference, as hwsim run prints them\n"
            "blocks              each multiplier, adder, wired shift against exact arithmetic so far\n"
            "load NAME=VALUE...  new inputs (the others kept) and start raised, once the last run is done\n"
            "help, quit\n";
  }

  schematics::Bench& s_;
  schematics::Values in_;        // the inputs loaded
  std::uint64_t started_ = 0;    // the clock they were loaded at
  std::ostream& out_;
  std::vector<const Signal*> all_;
  std::vector<const Signal*> watches_;
  std::vector<Break> breaks_;
  std::unique_ptr<Trace> trace_;
  BlockCheck check_; // from the first clock on, as run --blocks
};

} // namespace

int cmd_step(const RunOptions& o, std::istream& in, std::ostream& out) {
  auto inst = build(o.id, make_params(o.params, o.frac_bits, o.microcode, o.scheduling));
  auto& s = *inst.top;
  schematics::Values vals = parse_inputs(o.inputs);
  default_inputs(s, vals);
  try {
    s.begin(vals);
  } catch (const schematics::InputError& e) {
    throw UsageError(e.what());
  }
  out << fmt::format("{} — {}; inputs loaded, start raised; clock 0. Type help for commands.\n", s.info().id,
                     s.info().title);
  Session session(s, vals, out);
  for (std::string line; std::getline(in, line);)
    if (!session.command(line)) break;
  session.finish();
  return 0;
}

} // namespace hwsim::host
