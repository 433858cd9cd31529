// The pieces of `hwsim bench` (cmd_bench.cpp): one run of an engine, the
// schematics in the bench with their hwsim drivers (hwsim_drivers.cpp), the
// peers as child processes (peer_process.cpp), and a table's rows with their
// medians and ratios (bench_table.cpp).
#pragma once

#include "blocks/benches/ch4/fig4_10.hpp"
#include "blocks/figures/ch3/fig3_2.hpp"
#include "host/bench/lane_drivers.hpp"
#include "host/bench/workload.hpp"
#include "hwsim/schedule/schedule.hpp"

#include <chrono>
#include <cstdint>
#include <ctime>
#include <functional>
#include <latch>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace hwsim::host::bench {

/// One run of one engine: what it did, what it hashed, how long its clock
/// loop took (elaboration, ROM loading and file opening excluded).
struct Run {
  std::uint64_t clocks = 0;
  std::uint64_t pixels = 0; ///< results delivered (frame-buffer writes, pixels)
  std::uint64_t hash = 0;
  double wall_s = 0;
  double cpu_s = 0; ///< CPU time of the simulating thread(s)
  std::uint64_t vcd_bytes = 0;
  std::uint64_t all_clocks = 0; ///< lanes: every lane's clocks together (0: clocks)
};

inline double thread_cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Times the clock loop: wall clock and this thread's CPU time, into a Run
/// or a LaneRun.
struct Timer {
  std::chrono::steady_clock::time_point w0 = std::chrono::steady_clock::now();
  double c0 = thread_cpu_now();
  template <class R> void stop(R& r) const {
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    r.cpu_s = thread_cpu_now() - c0;
  }
};

/// Where parallel instances wait for each other once built.
struct StartLine {
  std::latch& all;
  bool passed = false;
  void wait() {
    passed = true;
    all.arrive_and_wait();
  }
};

using Driver = Run (*)(std::uint64_t clocks, const std::string& vcd, StartLine* go, Scheduling scheduling);

/// A schematic in the bench. To add one: a driver (hwsim_drivers.cpp, and
/// the stimulus in host/bench/workload.hpp), a row in cases(), and its peers
/// in tests/peers/.
struct Case {
  const char* id;
  const char* workload;
  std::uint64_t clocks, quick_clocks; ///< untraced runs; traced ones run a tenth
  Driver hwsim;
  bool peers = true; ///< false: no hand-written peer (tests/peers/) models it
  LaneRun (*lanes)(std::uint64_t clocks, int lanes) = nullptr;
  bool export_verilator = false; ///< a row of Verilator on its export (export_peer.hpp)
};

/// The schematics in the bench, in the table's order.
std::span<const Case> cases();

/// Span `sp` of the peers' stimulus into Fig. 3.2's inputs, its frame
/// buffer cleared for the span's m pixels (start is the caller's).
void load_span(figures::Fig3_2& s, const peers::Span32& sp);
/// Fig. 3.2's frame-buffer writes of the span into `h` in order, address
/// then data each; how many there were.
std::uint64_t mix_writes(const figures::Fig3_2& s, peers::Hash& h);

/// fig4_10's workload, span after span: one light, end normals up to 60°
/// apart, H anywhere, m = 2 … 256 (one draw after another from `rng`).
schematics::Fig4_10Bench::SpanInput fig4_10_span(schematics::Rng& rng);

// ---- peers (peer_process.cpp) ------------------------------------------------

struct Spawned {
  int status = -1; ///< exit status, or -1 if it could not run or was killed
  std::string out, err;
  double wall_s = 0, cpu_s = 0; ///< of the whole process
};

/// Runs argv[0] with its standard output and error captured.
Spawned spawn(const std::vector<std::string>& argv);

/// The result line: clocks=N pixels=P hash=H [wall_s=T cpu_s=C].
std::optional<Run> parse_result(const std::string& out);

/// The first line of `s`, or "no output".
std::string first_line(const std::string& s);

// ---- the table (bench_table.cpp) -------------------------------------------------

/// One row of the table: an engine in one configuration, run `repeats` times.
struct Row {
  std::string engine;
  std::string scheduling; ///< hwsim's: levelised or delta; empty for the peers
  unsigned threads = 1;
  bool trace = false;
  std::uint64_t clocks = 0;
  std::function<Run()> run; ///< throws std::runtime_error with a one-line reason
  std::vector<Run> runs;
  std::string error; ///< the peer failed; its speed does not count
  std::optional<bool> identical;
  int lanes = 1;         ///< instances in lock-step (scheduling "lanes")
  bool exported = false; ///< a Verilog peer on hwsim's export, not on tests/peers/
};

struct Summary {
  double wall_s = 0, cpu_s = 0, clocks_per_s = 0, pixels_per_s = 0;
  std::uint64_t pixels = 0, vcd_bytes = 0;
};

/// The medians of a row's runs and its speed.
Summary summarise(const Row& r);

/// A schematic's table: its title line, a line a row, and each row as JSON
/// into `jrows` (the rows' `identical` set already).
std::string table(const Case& c, const std::vector<Row>& rows, nlohmann::json& jrows);

} // namespace hwsim::host::bench
