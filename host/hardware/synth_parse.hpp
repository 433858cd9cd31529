// Reading what Yosys and nextpnr wrote: the cell statistics, nextpnr's
// report and its utilisation table, the tools' version lines.
#pragma once

#include "host/hardware/synth.hpp"

#include <filesystem>
#include <string>

namespace hwsim::hardware::detail {

/// The cells of a wrapped design, from Yosys's `stat -json`.
struct CellStats {
  Cells design, wrapper, total;
  bool transistors_exact = true;
};

/// Reads `stat -json` (`cells`) and, for the generic target, the same with
/// `-tech cmos` after the flip-flops were legalised (`area`; empty path:
/// none). The design is the one module the wrapper instantiates.
CellStats read_cell_stats(const std::filesystem::path& cells, const std::filesystem::path& area);

/// What nextpnr's --report says of the wrapper's clock and the cells used.
struct PlaceStats {
  std::optional<double> fmax_mhz;
  long logic_cells = 0, io = 0;
};
PlaceStats read_place_report(const std::filesystem::path& report, const std::string& clock);

/// The resources nextpnr's log lists as used beyond what the device has
/// ("ICESTORM_LC: 6001/ 5280 113%"), named as in Misfit.
std::vector<Misfit> read_overuse(const std::filesystem::path& log);

/// "0.23 (git sha1 7ce5011c24b)" from "Yosys 0.23 (git sha1 7ce5011c24b)";
/// "0.4-1+b1" from nextpnr's "(Version 0.4-1+b1)"; else the line itself.
std::string version_of(const std::string& line);

} // namespace hwsim::hardware::detail
