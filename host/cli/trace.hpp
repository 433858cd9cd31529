// A VCD of a schematic as the host asks for it, with its GTKWave save file:
// opened zoomed to the whole dump, with markers where start rose and where
// the computation was last done.
#pragma once

#include "blocks/figures/schematic.hpp"
#include "host/cli/cli_support.hpp"
#include "hwsim/trace/gtkw.hpp"
#include "hwsim/trace/vcd.hpp"

#include <cstdint>
#include <memory>
#include <utility>

namespace hwsim::host {

class Trace {
public:
  /// Starts dumping now, the file's folder made if missing; throws
  /// UsageError for a bad window or glob or a file that cannot be made, its
  /// message opening with `what` (the option or command that asked).
  Trace(schematics::Schematic& s, const VcdRequest& r, const std::string& what = "--vcd");
  ~Trace();
  /// Renames the VCD into place and writes the .gtkw beside it.
  void close();
  const std::string& path() const { return path_; }

private:
  class Marks;
  schematics::Schematic& s_;
  std::string path_;
  bool reals_;
  std::uint64_t begin_ps_ = 0, end_ps_ = UINT64_MAX; // the window asked for
  std::unique_ptr<VcdWriter> vcd_;
  std::unique_ptr<Marks> marks_;
};

/// `x.vcd` → `x.gtkw`.
std::string gtkw_path_for(const std::string& vcd_path);

/// "FROM:TO", each a time in ps, ns or us ("5ns:45ns", "5000:45000" in ps),
/// as picoseconds; throws UsageError naming `option`.
std::pair<std::uint64_t, std::uint64_t> parse_time_window(const std::string& text, const std::string& option);

} // namespace hwsim::host
