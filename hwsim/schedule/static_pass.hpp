// The levelised schedule at run time: the static order's calls side by
// side, and the pending flags a committed change sets for them.
#pragma once

#include "hwsim/core/signal.hpp"

#include <cstdint>
#include <vector>

namespace hwsim::schedule {

struct StaticPass {
  struct Call {
    void (*fn)(void*);
    void* obj;
  };
  std::vector<Call> calls;                // the static order's functions, side by side
  std::vector<std::uint8_t> pending;      // per process of the static order
  std::vector<std::uint8_t> group;        // per 8 of them: any pending
  std::uint8_t any = 0;                   // any of them pending
  std::uint8_t scratch = 0;               // what a change with no static reader sets instead
  std::vector<detail::Wake> wake_storage; // per signal, its static readers' flags

  /// Marks the process at `pos` of the order pending.
  void mark(std::uint32_t pos) { pending[pos] = group[pos >> 3] = any = 1; }

  /// Every pending process once, in the static order, group by group; false
  /// if none was pending. A process only marks processes after it, so a
  /// group's flags are read afresh as the scan reaches them, a group is done
  /// when the scan leaves it, and nothing is pending after the pass.
  bool run(); // (schedule/scheduler.cpp)
};

} // namespace hwsim::schedule
