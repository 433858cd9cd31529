// GTKWave save file (.gtkw) for a VCD of a module tree: one group per
// module instance, as the figure groups its blocks; fixed-point words shown
// as (signed) decimals with their binary point applied.
#pragma once

#include "hwsim/core/module.hpp"

#include <string>
#include <vector>

namespace hwsim {

struct GtkwOptions {
  bool reals = false; ///< the VCD has `<name>_real` vars: show those too
  std::string save_path; ///< where the save file itself goes (its [savefile] line), if known
};

/// Text of a save file that opens `vcd_path` showing `dumped` (the VCD's
/// signals) grouped by module under `top`.
std::string gtkw_text(const Module& top, const std::string& vcd_path, const std::vector<const Signal*>& dumped,
                      const GtkwOptions& opt = {});

} // namespace hwsim
