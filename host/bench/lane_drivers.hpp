// `hwsim bench`'s lane rows: L independent instances of a schematic in the
// lock-step lanes of the compiled schedule (compiled::Lanes), each lane fed
// a stimulus stream of its own — lane 0 the peers' (host/bench/workload.hpp),
// so its hash is the one every other engine must match; lane l the same
// stimulus drawn from seed + l.
#pragma once

#include <cstdint>

namespace hwsim::host {

struct LaneRun {
  std::uint64_t clocks = 0;     ///< lane 0's, as one instance counts them
  std::uint64_t hash = 0;       ///< lane 0's
  std::uint64_t all_clocks = 0; ///< every lane's together (whole runs only for fig4_10)
  std::uint64_t pixels = 0;     ///< every lane's results together
  double wall_s = 0, cpu_s = 0; ///< of the clock loop (the library built before)
};

/// The lane rows' drivers: `clocks` as the one-instance drivers take them.
LaneRun lanes_fig3_2(std::uint64_t clocks, int lanes);
LaneRun lanes_fig3_6(std::uint64_t clocks, int lanes);
LaneRun lanes_fig4_10(std::uint64_t clocks, int lanes);

} // namespace hwsim::host
