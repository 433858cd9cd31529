// What a simulator keeps of its compiled schedule (Scheduling::compiled):
// the library, the pointers it reaches, and what its edges can change.
#pragma once

#include "hwsim/compiled/compiled.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace hwsim {
class Signal;
struct Process;
} // namespace hwsim

namespace hwsim::compiled {

class Lanes;

/// What the compiled schedule runs (Simulator::compiled_plan): on a rising
/// edge the clocked processes in their edge order, then every static process
/// a clocked output reaches; after the host's writes the static processes
/// the hosted inputs reach — each list in the static order. Or why the
/// netlist cannot take it (`off`).
struct Plan {
  std::string off;
  const Signal* clk = nullptr;
  std::vector<Process*> rise;
  /// The static processes the edge or the inputs reach (or both).
  struct Static {
    Process* p;
    bool edge, inputs;
  };
  std::vector<Static> statics;
  /// The hosted inputs: the undriven signals no delta-scheduled process reads.
  std::vector<Signal*> hosted;
};

struct State {
  Library lib;
  std::vector<void*> ctx;
  // What a compiled edge can change — a rising edge: the clock and the
  // outputs of its processes; a falling edge: the clock, the host's writes
  // and the outputs of the processes those reach — and of those, the ones
  // marked for the tracers (found again when a signal is marked).
  std::vector<Signal*> edge_writes, input_writes;
  std::vector<Signal*> traced_edge, traced_inputs;
  // The hosted inputs: undriven signals no delta-scheduled process reads
  // (clocked and static ones may). The host's writes to them skip the update
  // list; a compiled falling edge commits them all, and the generic step
  // queues the written ones first (Simulator::queue_hosted).
  std::vector<Signal*> hosted;
  std::uint8_t hosted_dirty = 0;
  bool traced_lists_dirty = true;
  // Per signal, its word when a compiled edge last listed it or found it
  // unchanged; stale after a sample the compiled code did not make (the
  // tracers may have seen other words since).
  std::vector<std::uint64_t> seen;
  bool seen_stale = true;
};

} // namespace hwsim::compiled
