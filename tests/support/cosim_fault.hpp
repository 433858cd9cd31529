// The export's cosim must catch a broken block, whichever simulator runs
// the Verilog: one check, for Verilator and for Icarus alike.
#pragma once

#include "host/hardware/cosim.hpp"

#include <cstdint>
#include <filesystem>

namespace hwsim::testing {

/// Exports Fig. 2.5 with its adders' sums one bit narrow
/// (HWSIM_VERILOG_FAULT=Adder, for the call), cosimulates `clocks` clocks on
/// `simulator` in `work`, and checks that the first divergence is Sm1's sum
/// and the Verilog word is hwsim's less its top bit.
void check_narrow_adder_caught(hardware::Simulator simulator, std::uint64_t clocks, const std::filesystem::path& work);

} // namespace hwsim::testing
