// The session's names and what it shows: signals looked up as the VCD
// names them, print, display, info, list, expect, watch, set and the
// completion candidates.
#include "host/cli/step/help.hpp"
#include "host/cli/step/session.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <ostream>
#include <sstream>

namespace hwsim::host::step {

void Session::bind() {
  const auto& all = top().sim().signals();
  sigs_.assign(all.begin(), all.end());
  index_.clear();
  for (std::size_t i = 0; i < sigs_.size(); ++i) index_[sigs_[i]] = i;
  clk_ = index_of(top().clk());
  before_.resize(sigs_.size());
  for (std::size_t i = 0; i < sigs_.size(); ++i) before_[i] = sigs_[i]->read();
}

// A signal by its name below the schematic (PSm.q) or its full path.
const Signal* Session::find(const std::string& name) {
  const Signal* sig = top().device().find_signal(name);
  return sig ? sig : top().sim().find_signal(name);
}

NamedSignal Session::resolve(const std::string& name) {
  const Signal* sig = find(name);
  if (!sig) throw std::invalid_argument(fmt::format("unknown signal '{}' (names as in the VCD, e.g. PSm.q)", name));
  NamedSignal n{index_of(*sig), sig->format(), rel(*sig), nullptr, ""};
  if (auto* seq = top().sequencer(); seq && (sig == &seq->upc || sig == &seq->addr)) {
    n.labels = &seq->program().labels;
    n.labels_file = source_of(seq->program(), seq->program().code.size());
  }
  return n;
}

// A signal's name, a block's (PSm: each of its signals, SEQ.CROM's too),
// or a glob over the names (RG*.q, SEQ.*_en), in declaration order.
std::vector<std::size_t> Session::lookup_all(const std::string& name) {
  if (const Signal* sig = find(name)) return {index_of(*sig)};
  // A glob matches as --vcd-signals does; a block's name, what lies below it.
  const bool glob = name.find_first_of("*?[") != std::string::npos;
  const std::vector<std::string> pattern{glob ? name : name + ".*"};
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < sigs_.size(); ++i)
    if (glob_match_any(pattern, sigs_[i]->path())) out.push_back(i);
  if (out.empty())
    throw std::invalid_argument(glob ? fmt::format("no signal matches '{}'", name)
                                     : fmt::format("unknown signal '{}' (names as in the VCD, e.g. PSm.q; a "
                                                   "block's name or a glob such as RG* gives several)",
                                                   name));
  return out;
}

std::string Session::rel(const Signal& s) {
  const std::string p = s.path(), top_path = top().path();
  return p.rfind(top_path + ".", 0) == 0 ? p.substr(top_path.size() + 1) : p;
}

std::string Session::show_sig(std::size_t i, Radix r) {
  return show(rel(*sigs_[i]), sigs_[i]->format(), sigs_[i]->read(), r);
}

void Session::print(const std::vector<std::string>& args, Radix r) {
  if (args.empty()) throw std::invalid_argument("print needs a signal name");
  // Each name in turn: a bad one is an error after those before it print.
  for (const auto& a : args)
    for (std::size_t i : lookup_all(a)) out_ << show_sig(i, r) << "\n";
}

// Signals (names, blocks, globs), or one condition (what has an operator in
// it), shown at every stop.
void Session::add_display(const std::vector<std::string>& args, const std::string& rest, Radix r) {
  if (args.empty()) {
    show_displays();
    return;
  }
  if (rest.find_first_of("=<>!&|()") != std::string::npos ||
      (args.size() > 1 && (args[1] == "changed" || args[1] == "changes"))) {
    Display d{next_display_, r, "", {}, Condition::parse(rest, [this](const std::string& s) { return resolve(s); })};
    d.text = d.cond->text();
    ++next_display_;
    displays_.push_back(std::move(d));
    show_display(displays_.back());
    return;
  }
  for (const auto& a : args) {
    Display d{next_display_, r, a, lookup_all(a), std::nullopt};
    ++next_display_;
    displays_.push_back(std::move(d));
    show_display(displays_.back());
  }
}

void Session::show_display(const Display& d) {
  if (d.cond) {
    out_ << fmt::format("{}: {} = {}\n", d.number, d.text, d.cond->eval(sigs_, before_) ? "true" : "false");
    return;
  }
  for (std::size_t i : d.sigs) out_ << fmt::format("{}: {}\n", d.number, show_sig(i, d.radix));
}

void Session::show_displays() {
  for (const Display& d : displays_) show_display(d);
}

void Session::watch(const std::vector<std::string>& args) {
  if (args.empty()) throw std::invalid_argument("watch needs a signal name");
  for (const auto& a : args) {
    // A block or a glob: any of its signals changed.
    std::string text;
    for (std::size_t i : lookup_all(a)) text += (text.empty() ? "" : " || ") + rel(*sigs_[i]) + " changed";
    const int n = breaks_.add(BreakKind::watchpoint,
                              Condition::parse(text, [this](const std::string& s) { return resolve(s); }), sigs_);
    out_ << fmt::format("watchpoint {}: {}\n", n, a);
  }
}

std::vector<int> Session::numbers(const std::vector<std::string>& args) const {
  std::vector<int> out;
  for (const auto& a : args) {
    std::size_t used = 0;
    int n = -1;
    try {
      n = std::stoi(a, &used);
    } catch (...) {
      used = 0;
    }
    if (used == 0 || used != a.size() || n < 1)
      throw std::invalid_argument(fmt::format("'{}' is not a number from 1", a));
    out.push_back(n);
  }
  return out;
}

std::string Session::listing() {
  auto* seq = top().sequencer();
  if (seq == nullptr) return "combinational: no microprogram\n";
  const auto& p = seq->program();
  const bool running = seq->busy.bit() || top().start().bit();
  std::string out = fmt::format("{} — {} instructions\n", source_of(p, p.code.size()), p.code.size());
  for (std::size_t pc = 0; pc < p.code.size(); ++pc) {
    const auto& mi = p.code[pc];
    out += fmt::format("{} {:>3}  line {:<4} {}\n", running && seq->addr.read() == pc ? "=>" : "  ", pc, mi.line,
                       (mi.label.empty() ? "" : mi.label + ": ") + mi.text);
  }
  if (!running) out += fmt::format("(the sequencer is {})\n", seq->done.bit() ? "done" : "idle");
  return out;
}

void Session::info(const std::vector<std::string>& args) {
  if (args.empty()) throw std::invalid_argument("info takes breaks, display, signals, inputs or program");
  const std::string& what = args[0];
  if (what == "breaks" || what == "break" || what == "breakpoints" || what == "b" || what == "watch" ||
      what == "watchpoints") {
    out_ << breaks_.table();
  } else if (what == "display") {
    if (displays_.empty()) out_ << "no displays\n";
    for (const Display& d : displays_)
      out_ << fmt::format("{}: {}{}\n", d.number, d.radix == Radix::f ? "" : "/" + radix_name(d.radix) + " ", d.text);
  } else if (what == "signals") {
    const std::vector<std::string> glob(args.begin() + 1, args.end());
    for (std::size_t i = 0; i < sigs_.size(); ++i)
      if (glob_match_any(glob, sigs_[i]->path()))
        out_ << fmt::format("{:<28} {}\n", rel(*sigs_[i]), sigs_[i]->format().str());
  } else if (what == "inputs") {
    for (const HostLoad& l : tm_.history())
      out_ << fmt::format("{} clock {}: {}\n", &l == &tm_.inputs() ? "=>" : "  ", l.clock, inputs_text(l.in));
  } else if (what == "program") {
    out_ << listing();
  } else {
    throw std::invalid_argument(fmt::format("info {}: expected breaks, display, signals, inputs or program", what));
  }
}

void Session::expect(const std::string& text) {
  const Condition c = Condition::parse(text, [this](const std::string& s) { return resolve(s); });
  if (c.eval(sigs_, before_)) return;
  ++failures_;
  std::string where = terminal_ ? "" : fmt::format("<stdin>:{}: ", line_no_);
  err_ << fmt::format("{}expect failed at clock {}: {}\n", where, tm_.clock(), clip(c.text(), 1000));
  for (const NamedSignal& s : c.signals()) err_ << "  " << show_sig(s.index) << "\n";
}

void Session::set(const std::vector<std::string>& args) {
  if (args.size() == 2 && args[0] == "quiet" && (args[1] == "on" || args[1] == "off")) {
    quiet_ = args[1] == "on";
  } else if (args.size() == 2 && args[0] == "limit") {
    std::size_t used = 0;
    long long n = -1;
    try {
      n = std::stoll(args[1], &used);
    } catch (...) {
      used = 0;
    }
    if (used == 0 || used != args[1].size() || n < 0) throw std::invalid_argument("set limit takes a count (0: none)");
    limit_ = static_cast<std::size_t>(n);
  } else {
    throw std::invalid_argument("expected set quiet on|off or set limit N");
  }
}

std::vector<std::string> Session::complete(const std::string& before, const std::string& word) {
  (void)word;
  std::vector<std::string> words;
  std::istringstream ss(before);
  for (std::string w; ss >> w;) words.push_back(w);
  std::vector<std::string> out;
  const CommandHelp* c = words.empty() ? nullptr : find_command(words[0].substr(0, words[0].find('/')));
  if (words.empty() || (c && c->name == "help" && words.size() == 1)) {
    for (const CommandHelp& h : command_table()) {
      out.push_back(h.name);
      for (const auto& a : h.aliases) out.push_back(a);
    }
    return out;
  }
  if (c && c->name == "info" && words.size() == 1) return {"breaks", "display", "signals", "inputs", "program"};
  if (c && c->name == "set") {
    if (words.size() == 1) return {"quiet", "limit"};
    if (words.size() == 2 && words[1] == "quiet") return {"on", "off"};
    return {};
  }
  for (const Signal* s : sigs_) out.push_back(rel(*s));
  std::vector<const Module*> stack{&top().device()};
  while (!stack.empty()) {
    const Module* m = stack.back();
    stack.pop_back();
    for (const Module* ch : m->children()) {
      out.push_back(ch->path().substr(top().path().size() + 1));
      stack.push_back(ch);
    }
  }
  if (auto* seq = top().sequencer())
    for (const auto& [label, pc] : seq->program().labels) out.push_back(label);
  out.push_back("changed");
  return out;
}

} // namespace hwsim::host::step
