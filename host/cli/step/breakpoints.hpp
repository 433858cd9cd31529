// Breakpoints and watchpoints of a step session. A breakpoint fires on the
// clock its condition becomes true, not on every clock it stays true (so a
// `run` after a hit leaves a micro-loop instead of stopping each clock); a
// condition with a `changed` term is an event and fires on every clock it
// holds. A watchpoint is a breakpoint on `SIGNAL changed` that shows the
// old and new values. They share one numbering, as in gdb.
#pragma once

#include "host/cli/step/condition.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace hwsim::host::step {

enum class BreakKind : std::uint8_t { breakpoint, watchpoint };

struct Breakpoint {
  int number = 0;
  BreakKind kind = BreakKind::breakpoint;
  Condition cond;
  bool enabled = true;
  bool held = false; ///< the condition held at the last clock looked at
  std::uint64_t hits = 0;
};

class Breakpoints {
public:
  /// Adds one; what the condition holds now counts as its last state, so it
  /// fires only once it becomes true after this. Returns its number.
  int add(BreakKind kind, Condition cond, std::span<Signal* const> now);
  /// After a clock: every enabled one that fires, by number (their hit
  /// counts and states updated); `before` are the words before the clock.
  std::vector<const Breakpoint*> check(std::span<Signal* const> now, std::span<const std::uint64_t> before);
  /// After going to another clock (nothing fires): each one's state is
  /// what its condition holds there.
  void rebase(std::span<Signal* const> now);
  /// Throws std::invalid_argument for a number with no breakpoint.
  void remove(int number);
  void enable(int number, bool on, std::span<Signal* const> now);
  void clear() { list_.clear(); }
  const std::vector<Breakpoint>& list() const { return list_; }
  /// What `info breaks` prints.
  std::string table() const;

private:
  Breakpoint& at(int number);
  std::vector<Breakpoint> list_;
  int next_ = 1;
  std::vector<std::uint64_t> scratch_; // `before` for a rebase: the words as they are
};

} // namespace hwsim::host::step
