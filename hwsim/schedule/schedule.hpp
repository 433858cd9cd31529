// The three schedules a simulator can run its processes on, and what the
// levelised and compiled ones made of a netlist at elaboration.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace hwsim {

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
  /// every process (a call of its cell's op, hwsim/compiled/emit.hpp) as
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
  std::size_t static_processes = 0;  ///< combinational processes in the static order
  std::size_t levels = 0;            ///< longest chain of them, drivers before readers
  std::size_t delta_processes = 0;   ///< the rest: clocked, timed, and those in loops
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

} // namespace hwsim
