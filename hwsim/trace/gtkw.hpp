// GTKWave save file (.gtkw) for a VCD of a module tree: one group per
// module instance, as the figure groups its blocks; fixed-point words shown
// as (signed) decimals with their binary point applied; opened zoomed to the
// whole dump, with named markers (start, done) on it.
#pragma once

#include "hwsim/core/module.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace hwsim {

/// A named marker: GTKWave shows its name over the waves at `time`.
struct GtkwMarker {
  std::string name;
  std::uint64_t time = 0; ///< in the dump's units (ps)
};

struct GtkwOptions {
  /// The VCD has `<name>_real` vars: show those in place of the fixed-point
  /// words they mirror (the words stay in the VCD).
  bool reals = false;
  std::string save_path; ///< where the save file itself goes (its [savefile] line), if known
  /// The dump's first and last time: the file opens zoomed so that all of it
  /// fits the window, starting at `begin`.
  std::uint64_t begin = 0, end = 0;
  /// Named markers A, B, … in this order (at most 26); the primary marker
  /// goes on the last, so the signal list shows the values there.
  std::vector<GtkwMarker> markers;
};

/// Width in pixels of the wave area of a window of the size the save file
/// asks for ([size] 1400 900, [signals_width] 260, the tree pane open):
/// 841 measured under Xvfb with GTKWave 3.3.118, rounded down to leave room.
inline constexpr int gtkw_wave_width = 800;

/// The zoom that fits `span` time units into `width` pixels, as GTKWave's
/// own Zoom Best Fit computes it: −log2((span + 1) · 200 / width) (its zoom
/// unit is 1/200 of a time unit a pixel at zoom 0).
double gtkw_zoom(std::uint64_t span, int width = gtkw_wave_width);

/// Text of a save file that opens `vcd_path` showing `dumped` (the VCD's
/// signals) grouped by module under each of `tops`, in their order.
std::string gtkw_text(const std::vector<const Module*>& tops, const std::string& vcd_path,
                      const std::vector<const Signal*>& dumped, const GtkwOptions& opt = {});
/// The same for one module tree.
std::string gtkw_text(const Module& top, const std::string& vcd_path, const std::vector<const Signal*>& dumped,
                      const GtkwOptions& opt = {});

} // namespace hwsim
