#include "host/cli/step/breakpoints.hpp"

#include <fmt/format.h>
#include <stdexcept>

namespace hwsim::host::step {

namespace {
// The words as they are now: for a condition looked at without a clock,
// `changed` holds nowhere.
void words_now(std::span<Signal* const> now, std::vector<std::uint64_t>& out) {
  out.resize(now.size());
  for (std::size_t i = 0; i < now.size(); ++i) out[i] = now[i]->read();
}
} // namespace

int Breakpoints::add(BreakKind kind, Condition cond, std::span<Signal* const> now) {
  words_now(now, scratch_);
  Breakpoint b{next_++, kind, std::move(cond)};
  b.held = b.cond.eval(now, scratch_);
  list_.push_back(std::move(b));
  return list_.back().number;
}

std::vector<const Breakpoint*> Breakpoints::check(std::span<Signal* const> now, std::span<const std::uint64_t> before) {
  std::vector<const Breakpoint*> fired;
  for (Breakpoint& b : list_) {
    if (!b.enabled) continue;
    const bool held = b.cond.eval(now, before);
    // On entry into the condition; a `changed` condition at every change.
    if (held && (!b.held || b.cond.has_change())) {
      ++b.hits;
      fired.push_back(&b);
    }
    b.held = held;
  }
  return fired;
}

void Breakpoints::rebase(std::span<Signal* const> now) {
  words_now(now, scratch_);
  for (Breakpoint& b : list_) b.held = b.cond.eval(now, scratch_);
}

Breakpoint& Breakpoints::at(int number) {
  for (Breakpoint& b : list_)
    if (b.number == number) return b;
  throw std::invalid_argument(fmt::format("no breakpoint {} (info breaks lists them)", number));
}

void Breakpoints::remove(int number) {
  at(number);
  std::erase_if(list_, [&](const Breakpoint& b) { return b.number == number; });
}

void Breakpoints::enable(int number, bool on, std::span<Signal* const> now) {
  Breakpoint& b = at(number);
  if (on && !b.enabled) {
    // Its state while disabled was not followed: what holds now is its last.
    words_now(now, scratch_);
    b.held = b.cond.eval(now, scratch_);
  }
  b.enabled = on;
}

std::string Breakpoints::table() const {
  if (list_.empty()) return "no breakpoints or watchpoints\n";
  std::string out = "Num  Type        Enb  Hits  Condition\n";
  for (const Breakpoint& b : list_)
    out += fmt::format("{:<4} {:<11} {:<4} {:>4}  {}\n", b.number,
                       b.kind == BreakKind::breakpoint ? "breakpoint" : "watchpoint", b.enabled ? "y" : "n", b.hits,
                       b.cond.text());
  return out;
}

} // namespace hwsim::host::step
