// What the export's tests share: an environment variable set for a scope,
// a tool run with its whole output, and the checks that the export's cosim
// agrees with hwsim and catches a broken block, whichever simulator runs the
// Verilog (one check each, for Verilator and for Icarus alike).
#pragma once

#include "host/hardware/cosim.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace hwsim::testing {

/// An environment variable set for the scope (for this process and the
/// tools and hwsim it starts).
struct ScopedEnv {
  std::string name;
  ScopedEnv(const char* n, const std::string& v);
  ~ScopedEnv();
};

/// Runs a tool (argv[0] on the PATH) in `dir`, five minutes at most; its
/// status and its whole output (left in DIR/argv[0].log).
std::pair<int, std::string> tool(const std::vector<std::string>& argv, const std::filesystem::path& dir);

/// Exports schematic `id` (its defaults), cosimulates `clocks` clocks on
/// `simulator` in `work`, and checks that it ran bit for bit alike: no
/// divergence, every clock compared, every hwsim signal with a word in the
/// export compared (more than ten), more than one computation. The result,
/// for the caller's own checks.
hardware::CosimResult check_cosim_agrees(hardware::Simulator simulator, const char* id, std::uint64_t clocks,
                                         const std::filesystem::path& work);

/// Exports Fig. 2.5 with its adders' sums one bit narrow
/// (HWSIM_VERILOG_FAULT=Adder, for the call), cosimulates `clocks` clocks on
/// `simulator` in `work`, and checks that the first divergence is Sm1's sum
/// and the Verilog word is hwsim's less its top bit.
void check_narrow_adder_caught(hardware::Simulator simulator, std::uint64_t clocks, const std::filesystem::path& work);

} // namespace hwsim::testing
