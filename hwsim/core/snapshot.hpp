// A simulator's whole mutable state between time steps, as a value: what
// going back in time restores instead of building the netlist afresh and
// replaying from time 0 (docs/ARCHITECTURE.md, "Snapshots").
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hwsim {

/// What Simulator::snapshot() saves and Simulator::restore() puts back:
/// every signal's word, the host's writes not yet committed, time and its
/// counts, the timed events (a clock's next edge), each clock's place in
/// its cycle, and every cell's private state (pipelines, memories, records).
/// Opaque: only the simulator of the same netlist reads it.
class Snapshot {
public:
  /// Simulated time when it was taken (ps).
  std::uint64_t time() const { return now_; }
  /// Bytes it holds (for keeping a bounded number of them).
  std::size_t bytes() const;

private:
  friend class Simulator;
  struct Event {
    std::uint64_t time, seq;
    std::uint32_t process; // index in declaration order
  };
  struct ClockState {
    std::uint64_t next_rise, cycles;
    bool level, started;
  };
  struct Pending {
    std::uint32_t signal;
    std::uint64_t next;
  };

  std::uint64_t netlist_ = 0; // the netlist's fingerprint (Simulator::netlist_id)
  std::uint64_t now_ = 0, seq_ = 0, deltas_ = 0, direct_edges_ = 0;
  std::vector<std::uint64_t> words_;  // every signal's current word, by index
  std::vector<Pending> queued_;       // two-phase writes queued and not yet committed (the host's)
  std::vector<std::uint64_t> hosted_; // the compiled schedule's hosted inputs' next words
  std::uint8_t hosted_dirty_ = 0;
  std::vector<Event> events_;        // the event heap, as it stands
  std::vector<ClockState> clocks_;   // per clock process, in declaration order
  std::vector<std::uint64_t> state_; // every cell's state, end to end
  std::vector<std::size_t> records_; // the length of each record that grows, in the same order
};

} // namespace hwsim
