// hwsim's side of a co-simulation (cosim.hpp), shared by both simulators:
// the bench's sweep inputs, one computation after another (load, start,
// clock until done, the next), and the words of a clock as the export's
// harness or testbench takes and gives them.
#pragma once

#include "host/hardware/cosim.hpp"
#include "host/io/cleanup.hpp"

#include <chrono>

#include <cstdint>
#include <vector>

namespace hwsim::hardware {

class CosimDrive {
public:
  /// Throws SynthToolError if the bench has no sweep inputs.
  CosimDrive(Export& e, const CosimRequest& r);
  /// One clock: appends the top's input words before its edge and after it
  /// to `stim` (inputs() order, twice) and every probe's word after it to
  /// `want` (the design's probe order).
  void clock(std::vector<std::uint64_t>& stim, std::vector<std::uint64_t>& want);
  const std::vector<const Signal*>& inputs() const { return ins_; }
  std::uint64_t computations() const { return computations_; }

private:
  Export& e_;
  std::vector<const Signal*> ins_;
  std::vector<schematics::Values> sweep_;
  std::size_t next_ = 0;
  bool idle_ = true;
  std::uint64_t computations_ = 0;
};

/// The folder a simulator builds in: r.work (kept), or a fresh one under
/// $TMPDIR, removed at the end and by SIGINT, SIGTERM or SIGHUP before it.
class CosimWork {
public:
  explicit CosimWork(const CosimRequest& r);
  ~CosimWork();
  CosimWork(const CosimWork&) = delete;
  CosimWork& operator=(const CosimWork&) = delete;
  const std::filesystem::path path;

private:
  bool temp_;
  host::io::Cleanup on_signal_;
};

double seconds_since(std::chrono::steady_clock::time_point t);

/// The Icarus side (cosim_icarus.cpp).
CosimResult cosim_icarus(Export& e, const CosimRequest& r);

/// Probe `i`'s word differing at clock `clock` (1-based).
Divergence divergence(const verilog::Probe& p, std::uint64_t clock, std::uint64_t hwsim, std::uint64_t rtl);

} // namespace hwsim::hardware
