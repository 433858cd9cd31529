// The discrete-event kernel: integer-picosecond time, timed events, and delta
// cycles in three phases (evaluate, update, notify) as SystemC's crunch().
// The simulator owns time, the nets' registry, the processes and the
// scheduler; modules are handed a Simulator& and register with it. Its
// work is in files by role: elaboration (core/elaborate.cpp), the static
// order (schedule/levelise.cpp), the scheduler's loops
// (schedule/scheduler.cpp), the compiled schedule (compiled/), tracing
// (trace/tracing.cpp).
#pragma once

#include "hwsim/compiled/state.hpp"
#include "hwsim/core/process.hpp"
#include "hwsim/core/signal.hpp"
#include "hwsim/core/snapshot.hpp"
#include "hwsim/schedule/schedule.hpp"
#include "hwsim/schedule/static_pass.hpp"

#include <cstdint>
#include <deque>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace hwsim {

class Module;
class Clock;
struct Cell;

/// Netlist errors found at elaboration; one problem per line, each naming paths.
class ElaborationError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// A combinational loop that did not settle within the delta-cycle limit.
class CombinationalLoopError : public std::runtime_error {
public:
  CombinationalLoopError(const std::string& what, std::vector<std::string> nets)
      : std::runtime_error(what), signals(std::move(nets)) {}
  std::vector<std::string> signals; ///< paths that kept changing
};

/// An observer called once per time step after its deltas have settled
/// (never from inside the delta loop). One virtual call per time step, and
/// none at all when no tracer is attached.
class Tracer {
public:
  virtual ~Tracer() = default;
  virtual void sample(std::uint64_t time_ps) = 0;
};

class Simulator {
public:
  explicit Simulator(unsigned delta_limit = 1000, Scheduling scheduling = Scheduling::levelised)
      : delta_limit_(delta_limit), scheduling_(scheduling) {}
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// Checks the netlist (unbound inputs, format mismatches, double or missing
  /// drivers), freezes it, runs every combinational process once and settles.
  /// Throws ElaborationError listing every problem found.
  void elaborate();
  bool elaborated() const { return elaborated_; }

  /// Current simulated time in picoseconds.
  std::uint64_t now() const { return now_; }

  /// Runs `p` at absolute time `at_ps` (≥ now). Ties run in scheduling order.
  void schedule(Process& p, std::uint64_t at_ps);

  /// Runs delta cycles at the current time until nothing is runnable (after
  /// the host wrote inputs, say). Does not advance time.
  void settle();

  /// Processes every timed event up to and including `t_ps`, settling and
  /// sampling tracers after each time step; then time stands at `t_ps`.
  void run_until(std::uint64_t t_ps);
  /// Clock::step()'s usual case under the compiled schedule, inline: one
  /// whole clock of `c`, as run_until would run it, when the compiled
  /// schedule's untraced step can take it; false, having done nothing,
  /// otherwise.
  inline bool compiled_clock(Clock& c);

  /// Calls the tracers for the current time (the host, after writing inputs).
  void sample_tracers();

  void add_tracer(Tracer& t);
  void remove_tracer(Tracer& t);
  /// Asks for `s`'s changes to be listed for the tracers: while a tracer is
  /// attached, the update phase lists each marked signal once when it
  /// commits a change, and the list is emptied after each sample.
  void mark_traced(const Signal& s);
  /// The marked signals committed since the tracers were last sampled, each
  /// once, in commit order (some may have changed back); after an edge of
  /// the compiled schedule, which does not know which words it changed,
  /// every marked signal the edge could change.
  std::span<Signal* const> traced_changes() const { return {updates_.traced.data(), updates_.n_traced}; }

  const std::vector<Signal*>& signals() const { return signals_; }
  const std::vector<Module*>& tops() const { return tops_; }
  /// Every block's cell, in declaration order: what the back ends walk.
  const std::vector<Cell*>& cells() const { return cells_; }
  /// Full path lookup ("fig3_3.PSm.q"); nullptr if none.
  Signal* find_signal(const std::string& path) const;

  /// Delta cycles so far; under `levelised` a static pass counts as one.
  std::uint64_t delta_count() const { return deltas_; }
  Scheduling scheduling() const { return scheduling_; }
  /// The static schedule built at elaboration.
  const ScheduleStats& schedule_stats() const { return stats_; }
  unsigned delta_limit() const { return delta_limit_; }

  /// Clock edges run inline (the default): a clock's event, when nothing
  /// else is due or runnable, skips the event queue and the call to the
  /// clock's process; and when only rising-edge processes read the clock
  /// (each once) and no host write waits before a rising edge, its word
  /// commits directly and those processes run at once, with no delta's
  /// bookkeeping for it. Same values, deltas, order of processes and VCD as
  /// the generic step; off, every edge takes the generic step (for tests).
  void set_inline_clock_edges(bool on) {
    require_not_elaborated("change how clock edges run");
    inline_edges_ = on;
  }
  /// Edge commits (the default, under `levelised`): when every clocked
  /// process declares what it reads (Process::reads) and all rise on one
  /// clock, an output of theirs that no delta-scheduled process reads
  /// commits as it is written on the edge, and the edge's processes run in an
  /// order that puts every clocked reader of such an output before its
  /// driver; a cycle of such reads leaves its outputs two-phase. Its static
  /// readers still run only in the pass after the edge, so the values, the
  /// deltas and the VCD are the same as with every output two-phase, which
  /// is what off gives (for tests) and what `delta` always does.
  void set_edge_commits(bool on) {
    require_not_elaborated("change how clocked outputs commit");
    edge_commits_ = on;
  }

  /// Edges whose clock word committed directly (see set_inline_clock_edges).
  std::uint64_t direct_edge_count() const { return direct_edges_; }

  /// The whole mutable state between time steps (core/snapshot.cpp): after
  /// restore() the simulator runs on exactly as it did from where the
  /// snapshot was taken. Throws std::logic_error before elaboration, or in
  /// the middle of a time step (a process runnable or pending: only the
  /// host's writes may wait, which it saves).
  Snapshot snapshot() const;
  /// Puts a snapshot of this netlist back (taken here or in another
  /// simulator built the same way): words, time, events, clocks and cells'
  /// state. Throws std::invalid_argument for a snapshot of another netlist
  /// (other signals, processes, cells or constants), std::logic_error with a
  /// tracer attached (what it recorded cannot go back).
  void restore(const Snapshot& s);

private:
  friend class Signal;
  friend class In;
  friend class Module;
  friend class compiled::Lanes; // the template's words and state (compiled/lanes.cpp)

  // ---- registry (core/simulator.cpp) ----
  void register_signal(Signal& s);
  void register_top(Module& m) { tops_.push_back(&m); }
  Process& new_process();
  void require_not_elaborated(const char* what) const;

  // ---- snapshots (core/snapshot.cpp) ----
  std::uint64_t netlist_id() const; // a fingerprint of the netlist, computed once

  // ---- elaboration (core/elaborate.cpp) ----
  void levelise();
  void lay_out_calls();
  void use_direct_calls();
  void flatten_sensitivity(); // per signal, its readers; and what commits at once

  // ---- the scheduler (schedule/scheduler.cpp) ----
  template <bool Tracing> void settle_deltas(unsigned deltas);
  template <bool Tracing> void clock_edge(Process& gen);
  template <bool Tracing> std::size_t delta_step();
  void check_delta_limit(std::size_t n_changed); // at the limit: throws if anything is still pending
  bool levelised() const { return scheduling_ != Scheduling::delta; }
  void make_runnable(Process* p) {
    if (!p->queued) {
      p->queued = true;
      runnable_[n_runnable_++] = p;
    }
  }

  // ---- the compiled schedule (compiled/schedule.cpp, compiled/runner.cpp) ----
  compiled::Plan compiled_plan() const;
  void compile_schedule();
  bool compiled_run(std::uint64_t t_ps); // clock edges under the compiled schedule, as far as it can take them
  struct Event;
  // Whole clock cycles — the falling edge, which commits the host's writes,
  // and the rising edge — can run as one call of the compiled code: no
  // tracer, the clock the only event, nothing runnable, pending or queued
  // (none of which the compiled code changes).
  bool compiled_cycles_ready() const {
    return compiled_.lib.cycle != nullptr && tracers_.empty() && events_.size() == 1 && n_runnable_ == 0 &&
           updates_.n == 0 && !static_.any;
  }
  inline void compiled_cycle(Event& ev, Clock& c); // one such cycle of `ev`'s clock, high (core/clock.hpp)
  bool compiled_run_traced(Event& ev, Clock& clock, std::uint64_t t_ps);
  // Before the generic step: the hosted inputs written since the last commit
  // go on the update list, as two-phase writes would have.
  void queue_hosted() {
    if (!compiled_.hosted_dirty) return;
    compiled_.hosted_dirty = 0;
    for (Signal* const s : compiled_.hosted)
      if (!s->queued_ && s->next_ != *s->cur_) {
        s->queued_ = true;
        updates_.push(s);
      }
  }
  // Commits the host's queued writes (each once; one that changed nothing
  // changes nothing); returns whether any changed a word.
  bool commit_host_writes() {
    std::uint64_t changed = 0;
    Signal* const* const items = updates_.items.data();
    for (std::size_t i = 0, n = updates_.n; i < n; ++i) {
      Signal* const s = items[i];
      s->queued_ = false;
      const std::uint64_t next = s->next_;
      changed |= next ^ *s->cur_;
      *s->cur_ = next;
    }
    updates_.n = 0;
    return changed != 0;
  }

  // ---- tracing (trace/tracing.cpp) ----
  // Lists a committed change of `s` for the tracers, once per sample, if
  // they watch it (the update phase does the same with its lists in locals).
  void list_change(Signal& s) {
    if (s.traced_ && s.listed_ != updates_.sample) {
      s.listed_ = updates_.sample;
      updates_.traced[updates_.n_traced++] = &s;
    }
  }

  struct Event {
    std::uint64_t time;
    std::uint64_t seq;
    Process* p;
  };

  // Options, fixed before elaboration.
  unsigned delta_limit_;
  Scheduling scheduling_;
  bool elaborated_ = false;
  bool inline_edges_ = true;
  bool edge_commits_ = true;

  // Time and its counts.
  std::uint64_t now_ = 0;
  std::uint64_t seq_ = 0;
  std::uint64_t deltas_ = 0;
  std::uint64_t direct_edges_ = 0;

  // The netlist.
  std::vector<Module*> tops_;
  std::vector<Signal*> signals_;
  std::vector<std::uint64_t> words_; // every signal's current word, by index (from elaboration)
  std::deque<Process> processes_;    // stable addresses

  // The event-driven scheduler's arrays, sized at elaboration; never grown
  // in the cycle loop.
  detail::UpdateList updates_;
  std::vector<Process*> runnable_;
  std::vector<Process*> running_;
  std::size_t n_runnable_ = 0;
  std::vector<Process*> sens_storage_;
  std::vector<Event> events_; // binary min-heap on (time, seq)
  std::vector<Tracer*> tracers_;
  // The levelised schedule's static order, and the compiled schedule.
  schedule::StaticPass static_;
  compiled::State compiled_;
  ScheduleStats stats_;
  // The cells (owned by their modules), and their calls as the interpreter
  // runs them (lay_out_calls).
  std::vector<Cell*> cells_;
  std::vector<void*> frames_;
  std::vector<std::uint64_t> call_scratch_;
  mutable std::uint64_t netlist_id_ = 0; // 0: not computed yet
};

} // namespace hwsim
