// The levelised schedule's static order, found once at elaboration from
// the processes' sensitivity and drivers (nothing of the running simulator).
#pragma once

#include "hwsim/core/process.hpp"

#include <cstddef>
#include <deque>
#include <string>
#include <vector>

namespace hwsim::schedule {

struct StaticOrder {
  std::vector<Process*> order;       ///< the combinational processes outside loops, drivers first
  std::vector<std::string> in_loops; ///< those on loops (left to delta cycles), sorted labels
  std::size_t levels = 0;            ///< the longest chain of drivers in `order`
};

/// Orders the combinational processes (those with no rising-edge input) so
/// that every process comes after the drivers of the signals it is
/// sensitive to; `n_signals` is the netlist's signal count (indices below it).
StaticOrder levelise(std::deque<Process>& processes, std::size_t n_signals);

/// The clocked processes' edge order and the outputs that may commit at the
/// edge (Simulator::set_edge_commits), or why none may.
struct EdgePlan {
  std::vector<Signal*> at_edge;
  std::string off;
};

/// `change[i]` / `rise[i]`: the delta-scheduled change readers and the
/// rising-edge readers of signal i. Puts the clock's rising-edge readers
/// (its `rise` entry) in an order that lets `at_edge` commit as written.
EdgePlan plan_edge_commits(std::deque<Process>& processes, std::size_t n_signals,
                           const std::vector<std::vector<Process*>>& change, std::vector<std::vector<Process*>>& rise);

} // namespace hwsim::schedule
