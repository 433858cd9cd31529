// `hwsim bench`'s peer for fig4_10: the schematic's own export (`hwsim
// verilog`) under Verilator -O3 on one thread, driven span after span with
// the very input words hwsim's fig4_10 driver loads (written by hwsim into a
// stimulus file beforehand), its frame-buffer writes hashed as the driver
// hashes them. No hand-written Verilog models the whole subsystem; the
// export is the netlist hwsim simulates, co-simulated equal (`hwsim cosim`).
#pragma once

#include "host/bench/bench_rows.hpp"

#include <cstdint>
#include <string>

namespace hwsim::host::bench {

struct ExportPeer {
  std::string dir;       ///< the build: the harness and the ROM images it reads
  std::string exe;       ///< the harness
  std::string verilator; ///< its version line
  double build_s = 0;    ///< 0 when found in the cache
};

/// Builds fig4_10's export and its harness with Verilator (or finds the
/// build in hwsim's cache, under a hash of every file and flag), and writes
/// into `stimulus` the words of the fig4_10 workload's spans for at least
/// `clocks` clocks. Throws std::runtime_error naming what failed.
ExportPeer prepare_fig4_10_export(const std::string& stimulus, std::uint64_t clocks);

/// One run of the harness over `clocks` clocks (whole spans, as hwsim's
/// driver runs them). Throws std::runtime_error with the harness's message.
Run run_export_peer(const ExportPeer& p, const std::string& stimulus, std::uint64_t clocks);

} // namespace hwsim::host::bench
