// Going back in a step session. The simulator is deterministic, so the
// state at any clock is the state at an earlier one replayed with what the
// host did — the inputs it loaded and the clocks it loaded them at — up to
// that clock. The machine keeps snapshots of the bench's state (clock 0
// and one every so many clocks, thinned out on long runs so that at most a
// fixed number are kept) and goes back by restoring the nearest at or
// before the clock asked for and replaying from there. The history is kept
// past the clock gone back to: stepping on loads the same inputs again at
// the same clocks, until a new `load` forks it (and drops the snapshots
// after it).
#pragma once

#include "blocks/benches/catalogue.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace hwsim::host::step {

/// Inputs the host loaded (start raised with them) and the clock it did so at.
struct HostLoad {
  std::uint64_t clock = 0;
  schematics::Values in;
};

class TimeMachine {
public:
  using Build = std::function<schematics::Instance()>;
  /// Builds the schematic and loads `first` at clock 0. A snapshot every
  /// `every` clocks, at most `keep` of them (≥ 2): past that, every other
  /// one goes and the interval doubles.
  TimeMachine(Build build, schematics::Values first, std::uint64_t every = 256, std::size_t keep = 64);

  schematics::Bench& top() { return *inst_.top; }
  std::uint64_t clock() const { return inst_.top->clock().cycles(); }

  /// One clock; the loads recorded at the clock it reaches (a history gone
  /// back over) are made again, and returned.
  std::vector<const HostLoad*> step();
  /// Records inputs the session has just loaded; the history after this
  /// clock is forgotten.
  void loaded(schematics::Values in);
  /// The inputs in force now.
  const HostLoad& inputs() const { return loads_[applied_ - 1]; }
  const std::vector<HostLoad>& history() const { return loads_; }

  /// To clock `c`, back or forward: the state a fresh session reaches there
  /// with the same loads (each made at its clock, after that clock's edge).
  /// `stop`, polled each clock (Ctrl-C), ends the trip early where it is.
  /// Forward, a snapshot ahead (of a history gone back over) is taken only
  /// with `jump`: a session tracing to a VCD steps every clock, so the dump
  /// has them all. top() stays the same object (restored in place).
  void go_to(std::uint64_t c, bool (*stop)() = nullptr, bool jump = true);

  /// The clocks of the snapshots kept, in order (the first is clock 0).
  std::vector<std::uint64_t> snapshot_clocks() const;
  /// The interval between snapshots now.
  std::uint64_t snapshot_interval() const { return every_; }

  /// A fresh instance replayed to clock `c`, with `attach` called on it
  /// once the first inputs are loaded and `on_load` before each later load
  /// (a block check attached to it counts what a fresh run would).
  schematics::Instance replay_fresh(std::uint64_t c, const std::function<void(schematics::Bench&)>& attach,
                                    const std::function<void()>& on_load) const;

private:
  // Loads every recorded load due at `s`'s clock from index `next` on.
  std::size_t apply_due(schematics::Bench& s, std::size_t next, const std::function<void()>& on_load = {}) const;

  // A snapshot after the loads [0, applied) were made, at `clock`.
  struct Mark {
    std::uint64_t clock;
    std::size_t applied;
    schematics::Bench::Saved saved;
  };
  void mark();

  Build build_;
  schematics::Instance inst_;
  std::vector<HostLoad> loads_; // by clock; loads_[0] at clock 0
  std::size_t applied_ = 0;     // loads_[0, applied_) are made at the current clock
  std::vector<Mark> marks_;     // by clock; marks_[0] at clock 0
  std::uint64_t every_;
  std::size_t keep_;
};

} // namespace hwsim::host::step
