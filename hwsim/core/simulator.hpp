// The discrete-event kernel: integer-picosecond time, timed events, and delta
// cycles in three phases (evaluate, update, notify) as SystemC's crunch().
// The simulator owns time, the nets' registry, the processes and the
// scheduler; modules are handed a Simulator& and register with it.
#pragma once

#include "hwsim/compiled/compiled.hpp"
#include "hwsim/core/process.hpp"
#include "hwsim/core/signal.hpp"

#include <cstdint>
#include <deque>
#include <stdexcept>
#include <string>
#include <span>
#include <vector>

namespace hwsim {

class Module;
class Clock;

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

/// How the combinational processes are scheduled within a time step.
enum class Scheduling : std::uint8_t {
  /// Every process in delta cycles, as SystemC: a change wakes its readers
  /// in the next delta; the reference semantics.
  delta,
  /// Combinational processes outside loops run once each, in a static order
  /// found at elaboration (every reader after its drivers), their
  /// outputs committed as they are written. Registers, timed processes and
  /// combinational loops keep delta cycles. Settles to the same values as
  /// `delta` at every time step — the VCDs are the same — with fewer deltas.
  levelised,
  /// The levelised schedule compiled: at elaboration the simulator writes
  /// what every process computes (its block's emitter, hwsim/compiled/emit.hpp) as
  /// C++ in the static order — the clocked processes in their edge order,
  /// then the combinational ones a rising edge can change; and those the
  /// host's inputs can change — and builds it with the system's C++
  /// compiler (hwsim/compiled/compiled.hpp). A clock edge then runs that code on the
  /// signals' words: no process calls, no wake-ups (with a tracer attached,
  /// every marked signal listed for it after each edge). Everything else (settle(), a host write just before a rising
  /// edge) takes the levelised schedule's path, on the same words. Needs a
  /// netlist the levelised schedule leaves nothing to delta cycles in but
  /// its one clock and the clocked processes, every clocked output committed
  /// at the edge, and a compiled form for every process; otherwise it is the
  /// levelised schedule, and ScheduleStats::compiled_off says why. The same
  /// values at every edge as `levelised`, so the same outputs and VCDs; a
  /// compiled edge counts as one delta.
  compiled,
};

/// What the levelised schedule made of the netlist (zero for `delta`).
struct ScheduleStats {
  std::size_t static_processes = 0; ///< combinational processes in the static order
  std::size_t levels = 0;           ///< longest chain of them, drivers before readers
  std::size_t delta_processes = 0;  ///< the rest: clocked, timed, and those in loops
  std::vector<std::string> in_loops; ///< combinational processes left to delta cycles
  /// Per running clock (not stopped), how its edges run (see
  /// Simulator::set_inline_clock_edges).
  struct ClockEdges {
    std::string signal;       ///< the clock's signal path
    std::size_t rise_readers; ///< processes on its rising edge
    bool direct;              ///< read by nothing else: its word commits directly
    /// Outputs of its rising-edge processes that commit as they are written
    /// (see Simulator::set_edge_commits), and those left two-phase.
    std::size_t edge_committed = 0, two_phase = 0;
  };
  std::vector<ClockEdges> clocks;
  /// Why no output of a clocked process commits at the edge, if none does
  /// and some clocked process exists (empty otherwise).
  std::string edge_commits_off;
  /// Under Scheduling::compiled: why the netlist is not compiled (empty if
  /// it is), and if it is, the processes its rising edge runs (clocked
  /// ones included), those the host's inputs run, the inputs (undriven
  /// signals no delta-scheduled process reads, committed together at a
  /// falling edge), and the library.
  std::string compiled_off;
  std::size_t compiled_edge = 0, compiled_inputs = 0, compiled_hosted = 0;
  std::string compiled_library;
  bool compiled_built = false; ///< built by this elaboration (not found in the cache)
  std::string compiled_source; ///< the C++ it was built from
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

private:
  friend class Signal;
  friend class In;
  friend class Module;

  void register_signal(Signal& s);
  void register_top(Module& m) { tops_.push_back(&m); }
  Process& new_process();
  void require_not_elaborated(const char* what) const;

  template <bool Tracing> void settle_deltas(unsigned deltas);
  template <bool Tracing> void clock_edge(Process& gen);
  template <bool Tracing> std::size_t delta_step();
  bool static_pass();
  void compile_schedule();
  bool compiled_run(std::uint64_t t_ps); // clock edges under the compiled schedule, as far as it can take them
  struct Event;
  bool compiled_run_traced(Event& ev, Clock& clock, std::uint64_t t_ps);
  // Before the generic step: the hosted inputs written since the last commit
  // go on the update list, as two-phase writes would have.
  void queue_hosted() {
    if (!hosted_dirty_) return;
    hosted_dirty_ = 0;
    for (Signal* const s : hosted_)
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
  bool levelised() const { return scheduling_ != Scheduling::delta; }
  void check_delta_limit(std::size_t n_changed); // at the limit: throws if anything is still pending
  void levelise();
  // Which clocked outputs commit at the edge, and the edge's order.
  std::vector<Signal*> plan_edge_commits(const std::vector<std::vector<Process*>>& change,
                                         std::vector<std::vector<Process*>>& rise);

  // Lists a committed change of `s` for the tracers, once per sample, if
  // they watch it (the update phase does the same with its lists in locals).
  void list_change(Signal& s) {
    if (s.traced_ && s.listed_ != updates_.sample) {
      s.listed_ = updates_.sample;
      updates_.traced[updates_.n_traced++] = &s;
    }
  }

  void make_runnable(Process* p) {
    if (!p->queued) {
      p->queued = true;
      runnable_[n_runnable_++] = p;
    }
  }

  struct Event {
    std::uint64_t time;
    std::uint64_t seq;
    Process* p;
  };

  unsigned delta_limit_;
  Scheduling scheduling_;
  bool elaborated_ = false;
  std::uint64_t now_ = 0;
  std::uint64_t seq_ = 0;
  std::uint64_t deltas_ = 0;
  std::uint64_t direct_edges_ = 0;
  bool inline_edges_ = true;
  bool edge_commits_ = true;

  std::vector<Module*> tops_;
  std::vector<Signal*> signals_;
  std::vector<std::uint64_t> words_; // every signal's current word, by index (from elaboration)
  std::deque<Process> processes_; // stable addresses

  // Hot-path arrays, sized at elaboration; never grown in the cycle loop.
  detail::UpdateList updates_;
  std::vector<Process*> runnable_;
  std::vector<Process*> running_;
  std::size_t n_runnable_ = 0;
  std::vector<Process*> sens_storage_;
  std::vector<Event> events_; // binary min-heap on (time, seq)
  std::vector<Tracer*> tracers_;
  // The static schedule (levelised): the processes' calls in order, their
  // pending flags, and per signal the flags of its static readers.
  std::vector<std::uint8_t> pending_;       // per process of the static order
  std::vector<std::uint8_t> pending_group_; // per 8 of them: any pending
  std::uint8_t pending_any_ = 0;            // any of them pending
  std::uint8_t wake_scratch_ = 0;           // what a change with no static reader sets instead
  struct StaticCall {
    void (*fn)(void*);
    void* obj;
  };
  std::vector<StaticCall> static_calls_; // the static order's functions, side by side
  std::vector<detail::Wake> wake_storage_;
  // The compiled schedule (Scheduling::compiled), if the netlist compiled.
  compiled::Library lib_;
  std::vector<void*> lib_ctx_;
  // What a compiled edge can change — a rising edge: the clock and the
  // outputs of its processes; a falling edge: the clock, the host's writes
  // and the outputs of the processes those reach — and of those, the ones
  // marked for the tracers (found again when a signal is marked).
  std::vector<Signal*> edge_writes_, input_writes_;
  std::vector<Signal*> traced_edge_, traced_inputs_;
  // The hosted inputs: undriven signals no delta-scheduled process reads
  // (clocked and static ones may). The host's writes to them skip the update
  // list; a compiled falling edge commits them all, and the generic step
  // queues the written ones first (queue_hosted).
  std::vector<Signal*> hosted_;
  std::uint8_t hosted_dirty_ = 0;
  bool traced_lists_dirty_ = true;
  // Per signal, its word when a compiled edge last listed it or found it
  // unchanged; stale after a sample the compiled code did not make (the
  // tracers may have seen other words since).
  std::vector<std::uint64_t> seen_;
  bool seen_stale_ = true;
  ScheduleStats stats_;
};

} // namespace hwsim
